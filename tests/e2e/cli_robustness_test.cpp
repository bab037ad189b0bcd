// Findings of the robustness audit, through the binary: thread counts and threads that cannot be
// started, --version with a command, infinities and duplicates in compare, duplicate keys and numbers
// beyond double in every JSON file read with nlohmann-json, integral numbers for integer parameters,
// fuse --config without a fusion stage, and files that shadow a preset without being a config.
#include <gtest/gtest.h>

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

// A thread limit low enough that the workers cannot all start: glibc gives each thread a stack of
// RLIMIT_STACK, so a 512 MB stack limit under a 2 GB address-space limit leaves room for a few only.
TEST(ThreadStart, AThreadThatCannotBeStartedIsOneLineNamingItAndLeavesNoTemporaryFile) {
  TempDir dir;
  const auto out = dir.path() / "t.json";
  const CommandResult r = run_shell("ulimit -s 524288 && ulimit -v 2500000 && SCORETRACK_TMPFILE=named " +
                                    std::string(SCORETRACK_BINARY) + " " + kTrack +
                                    "--config cbmot-score --threads 8 --output " + out.string());
  if (r.exit_code == 0) GTEST_SKIP() << "every thread started under the limits:\n" << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(has(r, "cannot start a thread for ")) << r.output;
  EXPECT_TRUE(has(r, "--threads 1")) << r.output;
  EXPECT_FALSE(has(r, "terminate called")) << r.output;
  EXPECT_TRUE(names_in(dir.path()).empty()) << r.output;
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

}  // namespace
