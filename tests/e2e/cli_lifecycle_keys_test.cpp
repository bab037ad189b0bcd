// decay, score_update and score_model act in the score lifecycle only: with the count lifecycle a value
// other than the default is refused (exit code 2, one line naming the key) before anything is read or
// written, however it is given: a flag, --set, a config file, a per_class entry or a sweep grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>
#include <string>

#include "../io/test_files.hpp"
#include "cli.hpp"

namespace {

using scoretrack::testing::run;
using scoretrack::testing::TempDir;
using scoretrack::testing::with_folder;

#define SAMPLES SCORETRACK_SOURCE_DIR "/data_samples"
// A detection file that does not exist: a command that read it before refusing would exit 3, not 2.
#define NO_DETECTIONS "--detections @/missing.json"

struct MootCase {
  const char*
      args;  // "@" stands for a fresh folder holding the files below; @/out (file or folder) must not appear
  const char* message;  // part of the one error line
};

void PrintTo(const MootCase& c, std::ostream* os) {
  *os << c.args;
}

class CountLifecycleKey : public ::testing::TestWithParam<MootCase> {};

TEST_P(CountLifecycleKey, IsRefusedWithExitCode2BeforeAnyInputIsReadAndWritesNothing) {
  TempDir dir;
  dir.write("count-decay.json", R"({"preset": "centerpoint", "decay": 0.3})");
  dir.write("count-per-class.json",
            R"({"preset": "cbmot-count", "per_class": {"car": {"score_update": "max"}}})");
  dir.write("kalman-count.json", R"({"preset": "scoretrack", "lifecycle": "count"})");
  dir.write("grid.json", R"({"decay": [0, 0.1]})");
  const std::string args = with_folder(GetParam().args, dir.path().string());
  const auto r = run("-q " + args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out")) << args;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, CountLifecycleKey,
    ::testing::Values(
        MootCase{
            "track --config centerpoint --decay 0.2 " NO_DETECTIONS " --frames " SAMPLES
            "/frames_meta.json --output @/out",
            "invalid tracker config: decay 0.2 applies to the score lifecycle only (lifecycle is count)"},
        MootCase{"track --config centerpoint --score-update max " NO_DETECTIONS " --frames " SAMPLES
                 "/frames_meta.json --output @/out",
                 "invalid tracker config: score_update max applies to the score lifecycle only (lifecycle is "
                 "count)"},
        MootCase{"track --config cbmot-count --set decay=0.1 --dump-config",
                 "decay 0.1 applies to the score lifecycle only"},
        // The score preset's own decay, left behind by --lifecycle count.
        MootCase{"track --config cbmot-score --lifecycle count --dump-config",
                 "decay 0.2 applies to the score lifecycle only (lifecycle is count)"},
        MootCase{"track --config centerpoint --set score_model=" SCORETRACK_SOURCE_DIR
                 "/tests/tracking/data/score_model_small.json --dump-config",
                 "score_model " SCORETRACK_SOURCE_DIR
                 "/tests/tracking/data/score_model_small.json applies to the score lifecycle only"},
        MootCase{"track --config @/count-decay.json --dump-config",
                 "invalid tracker config: decay 0.3 applies to the score lifecycle only"},
        MootCase{
            "track --config @/count-per-class.json --dump-config",
            "invalid tracker config: per_class.car: score_update max applies to the score lifecycle only"},
        // Sweep: the grid is checked before the detections are looked at, and refused as a whole.
        MootCase{"sweep " NO_DETECTIONS " --dataroot " SAMPLES
                 " --config centerpoint --grid decay=0,0.1 --out @/out",
                 "grid: decay=0.1: invalid tracker config: decay 0.1 applies to the score lifecycle only "
                 "(lifecycle is count)"},
        MootCase{"sweep " NO_DETECTIONS " --dataroot " SAMPLES
                 " --config centerpoint --grid-file @/grid.json "
                 "--out @/out",
                 "grid: decay=0.1: invalid tracker config: decay 0.1 applies"},
        MootCase{"sweep " NO_DETECTIONS " --dataroot " SAMPLES
                 " --config cbmot-count --grid score_update=mul,max "
                 "--out @/out",
                 "grid: score_update=max: invalid tracker config: score_update max applies"},
        MootCase{"sweep " NO_DETECTIONS " --dataroot " SAMPLES
                 " --config centerpoint --grid lifecycle=score,count "
                 "--grid decay=0,0.2 --out @/out",
                 "grid: lifecycle=count decay=0.2: invalid tracker config: decay 0.2 applies"},
        MootCase{"sweep " NO_DETECTIONS " --dataroot " SAMPLES " --config cbmot-score --grid lifecycle=count "
                 "--out @/out",
                 "grid: lifecycle=count: invalid tracker config: decay 0.2 applies"},
        // Tune: the Kalman tracker's config with the count lifecycle and the preset's decay.
        MootCase{"tune " NO_DETECTIONS " --dataroot " SAMPLES " --base @/kalman-count.json --out @/out",
                 "decay 0.15 applies to the score lifecycle only (lifecycle is count)"}),
    [](const ::testing::TestParamInfo<MootCase>& info) {
      std::string name;
      for (const char* p = info.param.args; *p && *p != ' '; ++p) name += *p;
      name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
      return name + "_" + std::to_string(info.index);
    });

// The flags and --set values are checked together, after the last one: their order does not matter.
TEST(CountLifecycleKey, TheCountLifecycleWithTheDefaultsOfTheScoreKeysIsAcceptedInAnyOrder) {
  for (const std::string flags : {"--lifecycle count --decay 0", "--set lifecycle=count --set decay=0",
                                  "--set decay=0 --set lifecycle=count"}) {
    const auto r = run("track --config cbmot-score " + flags + " --dump-config");
    ASSERT_EQ(r.exit_code, 0) << flags << "\n" << r.output;
    EXPECT_NE(r.output.find("\"lifecycle\": \"count\""), std::string::npos) << r.output;
  }
}

// What --dump-config prints for the count presets (decay 0, mul) is a config that loads back to itself.
TEST(CountLifecycleKey, TheDumpedConfigOfACountPresetLoadsBack) {
  TempDir dir;
  for (const std::string preset : {"centerpoint", "cbmot-count"}) {
    const auto dumped = run("track --config " + preset + " --dump-config");
    ASSERT_EQ(dumped.exit_code, 0) << dumped.output;
    const auto file = dir.write(preset + ".json", dumped.output);
    const auto again = run("track --config " + file.string() + " --dump-config");
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_EQ(again.output, dumped.output) << preset;
  }
}

// The sweep of a count config over keys the count lifecycle uses still runs.
TEST(CountLifecycleKey, ASweepOfACountConfigOverItsOwnKeysRuns) {
  TempDir dir;
  const auto r =
      run("-q sweep --detections " SAMPLES "/detections.json --dataroot " SAMPLES
          " --config centerpoint --grid max_age=2,3 --grid decay=0 --grid score_update=mul --jobs 1 "
          "--out " +
          (dir.path() / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "results.jsonl"));
}

}  // namespace
