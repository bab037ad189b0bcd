// No option is accepted and then ignored: each pair of options in which one would have no effect is
// refused with exit code 2 on one line naming it, before anything is read or written.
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

struct PairCase {
  const char* args;     // "@" stands for a fresh folder; @/out must not appear
  const char* message;  // part of the one error line
};

void PrintTo(const PairCase& c, std::ostream* os) {
  *os << c.args;
}

class IgnoredOptionPair : public ::testing::TestWithParam<PairCase> {};

TEST_P(IgnoredOptionPair, IsRefusedWithExitCode2OnOneLineAndWritesNothing) {
  TempDir dir;
  const std::string args = with_folder(GetParam().args, dir.path().string());
  const auto r = run("-q " + args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out")) << args;
}

#define SAMPLES SCORETRACK_SOURCE_DIR "/data_samples"

INSTANTIATE_TEST_SUITE_P(
    Cli, IgnoredOptionPair,
    ::testing::Values(
        // The ground-truth cache: a folder given with --no-cache would be ignored.
        PairCase{"eval --results " SAMPLES "/detections.json --dataroot " SAMPLES
                 " --output-dir @/out --no-cache --cache-dir @/cache",
                 "excludes"},
        PairCase{"sweep --detections " SAMPLES "/detections.json --dataroot " SAMPLES
                 " --grid max_age=3 --out @/out --cache-dir @/cache --no-cache",
                 "excludes"},
        PairCase{"tune --detections " SAMPLES "/detections.json --dataroot " SAMPLES
                 " --out @/out/tuned.json --no-cache --cache-dir @/cache",
                 "excludes"},
        // --scenes replaces the split.
        PairCase{"tune --detections " SAMPLES "/detections.json --dataroot " SAMPLES
                 " --out @/out/tuned.json --split val --scenes scene-0001",
                 "either --split or --scenes"},
        // With --frames no table is read: --version names nothing.
        PairCase{"track --detections " SAMPLES "/detections.json --frames " SAMPLES
                 "/frames_meta.json --version v1.0-mini --output @/out/t.json",
                 "excludes"},
        PairCase{"fuse --tracks " SAMPLES "/camera_tracks.json --with " SAMPLES
                 "/camera_tracks.json --frames " SAMPLES
                 "/frames_meta.json --version v1.0-mini --output @/out/t.json",
                 "excludes"},
        // --dump-config without --output only prints the config.
        PairCase{"track --config cbmot-score --dump-config --detections " SAMPLES "/detections.json",
                 "track: --detections has no effect with --dump-config and no --output"},
        PairCase{"track --dump-config --frames " SAMPLES "/frames_meta.json",
                 "track: --frames has no effect with --dump-config"},
        PairCase{"fuse --dump-config --tracks " SAMPLES "/camera_tracks.json",
                 "fuse: --tracks has no effect with --dump-config"},
        PairCase{"persist --dump-config --output @/out/map.json",
                 "persist --dump-config prints the config and exits: --output has no effect with it"},
        // The learned update's model, given to a config that never runs it.
        PairCase{"track --config cbmot-score --score-model " SCORETRACK_SOURCE_DIR
                 "/tests/tracking/data/score_model_small.json --dump-config",
                 "is read by score_update learned only (score_update is mul)"},
        // (The count lifecycle runs no score update at all: cli_lifecycle_keys_test.cpp.)
        PairCase{"track --config centerpoint --score-update learned --score-model " SCORETRACK_SOURCE_DIR
                 "/tests/tracking/data/score_model_small.json --dump-config",
                 "score_update learned applies to the score lifecycle only (lifecycle is count)"},
        // Each fitting method has its own options.
        PairCase{"learn-update --pairs @/pairs.json --out @/out/m.json --method isotonic --epochs 5",
                 "learn-update: --epochs has no effect with --method isotonic"},
        PairCase{"learn-update --pairs @/pairs.json --out @/out/m.json --method isotonic --seed 1",
                 "learn-update: --seed has no effect with --method isotonic"},
        PairCase{"learn-update --pairs @/pairs.json --out @/out/m.json --bins 10",
                 "learn-update: --bins has no effect with --method network"},
        // sweep's own options do nothing for `sweep merge`.
        PairCase{"sweep --metric hota merge @ --out @/out", "--metric was given to sweep, not to merge"},
        // --ois draws no tracking detections, even with the default detector named.
        PairCase{"simulate --ois --detector centerpoint --out @/out",
                 "shape the tracking detections, not --ois"}),
    [](const ::testing::TestParamInfo<PairCase>& info) {
      std::string name;
      for (const char* p = info.param.args; *p && *p != ' '; ++p) name += *p;
      name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
      std::erase(name, '-');
      return name + "_" + std::to_string(info.index);
    });

}  // namespace
