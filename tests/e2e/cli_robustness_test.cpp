// Findings of the robustness audit, through the binary: thread counts and threads that cannot be
// started, --version with a command, infinities and duplicates in compare, duplicate keys and numbers
// beyond double in every JSON file read with nlohmann-json, integral numbers for integer parameters,
// fuse --config without a fusion stage, and files that shadow a preset without being a config.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include "../io/test_files.hpp"
#include "cli.hpp"

namespace {

namespace fs = std::filesystem;
using scoretrack::testing::CommandResult;
using scoretrack::testing::read_file;
using scoretrack::testing::run;
using scoretrack::testing::run_shell;
using scoretrack::testing::TempDir;

const std::string kData = std::string(SCORETRACK_SOURCE_DIR) + "/data_samples";
const std::string kTrack =
    "track --detections " + kData + "/detections.json --dataroot " + kData + " --split val ";

bool has(const CommandResult& r, const std::string& text) {
  return r.output.find(text) != std::string::npos;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// --- threads -------------------------------------------------------------------------------------------

TEST(ThreadCounts, EveryThreadsAndJobsOptionIsBoundedAt256) {
  TempDir dir;
  const std::string out = " --output " + (dir.path() / "t.json").string();
  const std::string cases[] = {
      kTrack + "--config cbmot-score --threads 100000" + out,
      kTrack + "--config cbmot-score --threads 257" + out,
      "eval --results x.json --dataroot " + kData + " --output-dir " + (dir.path() / "ev").string() +
          " --threads 100000",
      "sweep --detections x.json --dataroot " + kData + " --grid decay=0.1 --out " +
          (dir.path() / "sw").string() + " --jobs 100000",
      "tune --detections x.json --dataroot " + kData + " --out " + (dir.path() / "tu.json").string() +
          " --threads 100000",
      "render --results x.json --dataroot " + kData + " --scene scene-0003 --out " +
          (dir.path() / "r").string() + " --threads 100000",
  };
  for (const auto& args : cases) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_TRUE(has(r, "0 to 256")) << args << "\n" << r.output;
  }
  EXPECT_TRUE(names_in(dir.path()).empty());
}

TEST(ThreadCounts, TrackStartsNoMoreWorkersThanScenes) {
  TempDir dir;
  const auto one = dir.path() / "one.json";
  const auto many = dir.path() / "many.json";
  ASSERT_EQ(run(kTrack + "--config cbmot-score --threads 1 --output " + one.string()).exit_code, 0);
  // 256 workers for the 4 sample scenes: 4 are started, the output is the same.
  const CommandResult r = run(kTrack + "--config cbmot-score --threads 256 --output " + many.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(one), read_file(many));
}

// The binary to run under an address-space limit. An AddressSanitizer build reserves terabytes of shadow
// memory and cannot start under one at all, so scripts/test.sh runs these tests once more against its
// unsanitized build (SCORETRACK_UNSANITIZED_BINARY); under ASan alone they are skipped.
std::string limited_binary() {
  if (const char* b = std::getenv("SCORETRACK_UNSANITIZED_BINARY")) return b;
#if defined(__SANITIZE_ADDRESS__)
  return "";
#else
  return SCORETRACK_BINARY;
#endif
}

// A thread limit low enough that the workers cannot all start: glibc gives each thread a stack of
// RLIMIT_STACK, so a 512 MB stack limit under a 2 GB address-space limit leaves room for a few only.
TEST(ThreadStart, AThreadThatCannotBeStartedIsOneLineNamingItAndLeavesNoTemporaryFile) {
  const std::string bin = limited_binary();
  if (bin.empty()) GTEST_SKIP() << "an ASan build cannot run under an address-space limit";
  TempDir dir;
  const auto out = dir.path() / "t.json";
  const CommandResult r =
      run_shell("ulimit -s 524288 && ulimit -v 2500000 && SCORETRACK_TMPFILE=named " + bin + " " + kTrack +
                "--config cbmot-score --threads 8 --output " + out.string());
  if (r.exit_code == 0) GTEST_SKIP() << "every thread started under the limits:\n" << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(has(r, "cannot start a thread for ")) << r.output;
  EXPECT_TRUE(has(r, "--threads 1")) << r.output;
  EXPECT_FALSE(has(r, "terminate called")) << r.output;
  EXPECT_TRUE(names_in(dir.path()).empty()) << r.output;
}

TEST(ThreadStart, EvalWithoutThreadsToReadWithIsOneLineNamingWhatCouldNotStart) {
  const std::string bin = limited_binary();
  if (bin.empty()) GTEST_SKIP() << "an ASan build cannot run under an address-space limit";
  TempDir dir;
  const auto tracks = dir.path() / "tracks.json";
  ASSERT_EQ(run(kTrack + "--config cbmot-score --threads 1 --output " + tracks.string()).exit_code, 0);
  const auto out = dir.path() / "ev";
  const CommandResult r =
      run_shell("ulimit -s 1048576 && ulimit -v 1500000 && " + bin + " eval --results " + tracks.string() +
                " --dataroot " + kData + " --split val --threads 8 --output-dir " + out.string());
  if (r.exit_code == 0) GTEST_SKIP() << "every thread started under the limits:\n" << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(has(r, "cannot start a thread for ")) << r.output;
  EXPECT_FALSE(has(r, "terminate called")) << r.output;
  EXPECT_FALSE(fs::exists(out / "metrics_summary.json")) << r.output;
}

// --- --version -----------------------------------------------------------------------------------------

TEST(VersionFlag, WithACommandOrOtherArgumentsIsRefusedNotRunInstead) {
  TempDir dir;
  const auto out = dir.path() / "vv.json";
  CommandResult r = run("--version " + kTrack + "--config cbmot-score --output " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "--version takes no command")) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = run("-V --bogus");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  // After the command, -V and a --version of a command without its own (a database folder) reach the
  // global flag.
  r = run(kTrack + "--config cbmot-score --output " + out.string() + " -V");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = run("compare a.json b.json --version");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "--version takes no command")) << r.output;
  r = run("eval --results x.json --dataroot " + kData + " --version v1.0-nope --output-dir " +
          (dir.path() / "ev").string());
  EXPECT_FALSE(has(r, "--version takes no command")) << r.output;  // eval's own --version
  r = run("--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r, "scoretrack ")) << r.output;
}

// --- compare -------------------------------------------------------------------------------------------

class CompareInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const auto tracks = dir_->path() / "tracks.json";
    ASSERT_EQ(run(kTrack + "--config cbmot-score --output " + tracks.string()).exit_code, 0);
    const CommandResult r = run("eval --results " + tracks.string() + " --dataroot " + kData +
                                " --split val --output-dir " + (dir_->path() / "ev").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { delete dir_; }

  static std::string summary() { return read_file(dir_->path() / "ev" / "metrics_summary.json"); }
  // The summary with the overall `metric` replaced by `token` (e.g. Python's -Infinity).
  static fs::path with_metric(const std::string& name, const std::string& metric, const std::string& token) {
    const std::string text = std::regex_replace(summary(), std::regex("(\n  \"" + metric + "\": )[^,\n]+"),
                                                "$1" + token, std::regex_constants::format_first_only);
    return dir_->write(name, text);
  }
  static std::string base() { return (dir_->path() / "ev").string(); }

  static inline TempDir* dir_ = nullptr;
};

TEST_F(CompareInputs, AMinusInfiniteAmotaIsShownAsInfAndIsARegressionEvenWithAllowNan) {
  const auto ninf = with_metric("ninf.json", "amota", "-Infinity");
  for (const std::string flag : {"", " --allow-nan"}) {
    const CommandResult r = run("compare " + ninf.string() + " " + base() + flag);
    EXPECT_EQ(r.exit_code, 1) << flag << "\n" << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("amota +-inf "))) << r.output;
    EXPECT_TRUE(has(r, "amota: -inf against baseline")) << r.output;
    EXPECT_FALSE(has(r, "amota: nan")) << r.output;
  }
  const auto inf_ids = with_metric("inf_ids.json", "ids", "Infinity");
  const CommandResult r =
      run("compare " + inf_ids.string() + " " + base() + " --allow-nan --tolerance ids=10%");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const CommandResult same =
      run("compare " + inf_ids.string() + " " + inf_ids.string() + " --tolerance ids=1");
  EXPECT_EQ(same.exit_code, 0) << same.output;  // an unchanged infinity is no regression
}

TEST_F(CompareInputs, AMetricGivenTwiceInToleranceIsRefused) {
  const CommandResult r = run("compare " + base() + " " + base() + " --tolerance amota=0.1,amota=0.2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "--tolerance: metric 'amota' is given twice")) << r.output;
}

TEST_F(CompareInputs, ADuplicateKeyInASummaryIsBadInputNamingFileAndKey) {
  std::string text = summary();
  text.insert(text.rfind('}'), ", \"amota\": 0.1");
  const auto dup = dir_->write("dupk.json", text);
  const CommandResult r = run("compare " + dup.string() + " " + base());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(has(r, "dupk.json: key 'amota' is given twice")) << r.output;
}

// --- duplicate keys and numbers in config files --------------------------------------------------------

TEST(JsonFiles, ADuplicateKeyInAnyConfigIsRefusedNamingFileAndKey) {
  TempDir dir;
  const auto cfg = dir.write("c2.json", R"({"preset":"cbmot-score","decay":0.1,"decay":0.9})");
  CommandResult r = run("track --config " + cfg.string() + " --dump-config");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "c2.json: key 'decay' is given twice")) << r.output;

  const auto nested = dir.write("c3.json", R"({"preset":"cbmot-score","max_distance":{"car":1,"car":2}})");
  r = run("track --config " + nested.string() + " --dump-config");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "c3.json: max_distance: key 'car' is given twice")) << r.output;

  const auto grid = dir.write("g1.json", R"({"decay":[0.1,0.2],"decay":[0.3]})");
  r = run("sweep --detections " + kData + "/detections.json --dataroot " + kData +
          " --config cbmot-score --jobs 1 --grid-file " + grid.string() + " --out " +
          (dir.path() / "sw").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "g1.json: key 'decay' is given twice")) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "sw" / "results.jsonl"));

  const CommandResult preset = run("presets tracking_nips_2019");
  ASSERT_EQ(preset.exit_code, 0);
  std::string eval_text = preset.output.substr(preset.output.find('{'));
  eval_text.insert(eval_text.rfind('}'), ", \"dist_th_tp\": 0.5");
  const auto eval_cfg = dir.write("evcfg.json", eval_text);
  r = run("eval --results x.json --dataroot " + kData + " --config " + eval_cfg.string() + " --output-dir " +
          (dir.path() / "ev").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "evcfg.json: key 'dist_th_tp' is given twice")) << r.output;
}

TEST(JsonFiles, ADuplicateKeyInTrainingPairsOrAScoreModelIsRefused) {
  TempDir dir;
  const auto pairs = dir.write("dup.json", R"({"data": [[[0.5,0.5],1.0],[[0.2,0.3],0.0]], "data": []})");
  CommandResult r = run("learn-update --pairs " + pairs.string() + " --out " +
                        (dir.path() / "m.json").string() + " --method isotonic");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(has(r, "dup.json: key 'data' is given twice")) << r.output;

  const auto good = dir.write("ok.json", R"({"data": [[[0.5,0.5],1.0],[[0.2,0.3],0.0]]})");
  const auto model = dir.path() / "model.json";
  ASSERT_EQ(run("learn-update --pairs " + good.string() + " --out " + model.string() + " --method isotonic")
                .exit_code,
            0);
  std::string text = read_file(model);
  text.insert(text.find('{') + 1, "\"format\": \"x\", ");
  const auto dup_model = dir.write("dupm.json", text);
  r = run(kTrack + "--config cbmot-score --score-update learned --score-model " + dup_model.string() +
          " --output " + (dir.path() / "l.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "dupm.json: key 'format' is given twice")) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "l.json"));
}

TEST(JsonFiles, ADuplicateKeyInTheDetectionsMetaIsBadInput) {
  TempDir dir;
  std::string text = read_file(kData + "/detections.json");
  text.insert(text.find('{', text.find("\"meta\"")) + 1, "\"use_camera\": false, ");
  const auto det = dir.write("dmeta.json", text);
  const auto out = dir.path() / "t.json";
  const CommandResult r = run("track --detections " + det.string() + " --dataroot " + kData +
                              " --split val --config cbmot-score --output " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(has(r, "dmeta.json: \"meta\": key 'use_camera' is given twice")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(JsonFiles, ANumberBeyondDoubleNamesItsKey) {
  TempDir dir;
  const auto cfg = dir.write("c17.json", R"({"preset":"cbmot-score","decay":1e400})");
  CommandResult r = run("track --config " + cfg.string() + " --dump-config");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "c17.json: decay: a number is out of range")) << r.output;
  const auto pairs = dir.write("big.json", R"({"data": [[[0.5,1e400],1.0]]})");
  r = run("learn-update --pairs " + pairs.string() + " --out " + (dir.path() / "m.json").string() +
          " --method isotonic");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(has(r, "big.json: data[0][0][1]: a number is out of range")) << r.output;
}

TEST(JsonFiles, IntegerParametersTakeIntegralNumbersInAnySpelling) {
  TempDir dir;
  for (const std::string spelling : {"4E1", "40.0", "4e+1"}) {
    const auto cfg = dir.write("c4.json", R"({"preset":"cbmot-score","max_age":)" + spelling + "}");
    const CommandResult r = run("track --config " + cfg.string() + " --dump-config");
    ASSERT_EQ(r.exit_code, 0) << spelling << "\n" << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("\"max_age\": 40\\b"))) << r.output;
  }
  CommandResult r = run("track --config cbmot-score --set max_age=1e1 --dump-config");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("\"max_age\": 10\\b"))) << r.output;
  const auto frac = dir.write("c5.json", R"({"preset":"cbmot-score","max_age":40.5})");
  r = run("track --config " + frac.string() + " --dump-config");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "expected an integer, got 40.5")) << r.output;
}

// --- fuse --config, presets ----------------------------------------------------------------------------

TEST(FuseConfig, AConfigWithoutAFusionStageIsRefusedNotIgnored) {
  TempDir dir;
  const CommandResult r =
      run("fuse --tracks x.json --with " + kData + "/camera_tracks.json --dataroot " + kData +
          " --split val --config cbmot-score --output " + (dir.path() / "fu.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "fuse --config cbmot-score: the config has no \"fusion\" object")) << r.output;
  EXPECT_TRUE(names_in(dir.path()).empty());
}

TEST(Presets, AFileNamedLikeAPresetThatIsNoJsonConfigLeavesThePresetInForce) {
  TempDir dir;
  fs::copy_file(SCORETRACK_BINARY, dir.path() / "scoretrack");  // running from build/
  const CommandResult r = run_shell("cd '" + dir.path().string() + "' && " + SCORETRACK_BINARY +
                                    " track --config scoretrack --dump-config");
  ASSERT_EQ(r.exit_code, 0) << r.output.substr(0, 2000);
  EXPECT_TRUE(has(r, "is not a JSON config, the preset is used")) << r.output;
  const CommandResult preset = run("track --config scoretrack --dump-config");
  ASSERT_EQ(preset.exit_code, 0);
  EXPECT_EQ(r.output.substr(r.output.find('{')), preset.output.substr(preset.output.find('{')));
}

}  // namespace
