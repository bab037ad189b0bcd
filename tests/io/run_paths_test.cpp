#include "scoretrack/io/run_paths.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scoretrack/core/error.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using scoretrack::ConfigError;
using scoretrack::io::check_run_paths;
using scoretrack::io::PathRole;
using scoretrack::io::same_file;
using scoretrack::testing::TempDir;

// The message of the ConfigError check_run_paths throws, or "" when it accepts the paths.
std::string refusal(const std::vector<scoretrack::io::RunPath>& paths) {
  try {
    check_run_paths("cmd", paths);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SameFile, IsTheSameInodeThroughASymlinkOrAHardLinkAndTheSameResolvedNameOtherwise) {
  TempDir dir;
  const auto a = dir.write("a.json", "{}");
  fs::create_symlink(a, dir.path() / "sym.json");
  fs::create_hard_link(a, dir.path() / "hard.json");
  fs::create_directory_symlink(dir.path(), dir.path() / "up");
  EXPECT_TRUE(same_file(a, dir.path() / "sym.json"));
  EXPECT_TRUE(same_file(a, dir.path() / "hard.json"));
  fs::create_directory(dir.path() / "sub");
  EXPECT_TRUE(same_file(a, dir.path() / "up" / "sub" / ".." / "a.json"));
  // Not existing yet: compared by the resolved absolute path, trailing separators ignored.
  EXPECT_TRUE(same_file(dir.path() / "new" / "x.json", dir.path() / "up" / "new" / "." / "x.json"));
  EXPECT_TRUE(same_file(dir.path() / "new", dir.path() / "new/"));
  EXPECT_FALSE(same_file(a, dir.path() / "b.json"));
  dir.write("b.json", "{}");
  EXPECT_FALSE(same_file(a, dir.path() / "b.json"));
}

TEST(RunPaths, AcceptsDistinctFilesAndSkipsFlagsNotGiven) {
  TempDir dir;
  const auto in = dir.write("in.json", "{}");
  EXPECT_EQ(refusal({{"--in", in, PathRole::input},
                     {"--out", dir.path() / "out.json", PathRole::output},
                     {"--side", "", PathRole::output},
                     {"--dir", dir.path() / "d", PathRole::output_folder, {"summary.json", "*.png"}},
                     {"--plots", dir.path() / "d", PathRole::output_folder, {"*.svg"}},
                     {"--config", "cbmot-score", PathRole::config}}),
            "");
}

TEST(RunPaths, RefusesTwoOutputsOfOneFileNamingTheLaterFlag) {
  TempDir dir;
  EXPECT_EQ(refusal({{"--output", dir.path() / "o.json", PathRole::output},
                     {"--pairs", dir.path() / "o.json", PathRole::output}}),
            "cmd: --pairs " + (dir.path() / "o.json").string() + " is also --output; choose another path");
}

TEST(RunPaths, RefusesAnOutputOverAnInputOrAnExistingConfigFile) {
  TempDir dir;
  const auto in = dir.write("in.json", "{}");
  EXPECT_NE(refusal({{"--in", in, PathRole::input}, {"--out", in, PathRole::output}})
                .find("cmd: --out " + in.string() + " is the --in input; choose another path"),
            std::string::npos);
  EXPECT_NE(refusal({{"--config", in, PathRole::config}, {"--out", in, PathRole::output_new_folder}}), "");
  // A preset name is no file: an output of that name replaces nothing.
  EXPECT_EQ(refusal({{"--config", dir.path() / "preset", PathRole::config},
                     {"--out", dir.path() / "preset", PathRole::output}}),
            "");
}

TEST(RunPaths, RefusesAnOutputAmongAFoldersFilesAndAFolderWritingOverAnInput) {
  TempDir dir;
  const auto d = dir.path() / "d";
  EXPECT_NE(refusal({{"--dir", d, PathRole::output_folder, {"summary.json"}},
                     {"--events", d / "summary.json", PathRole::output_new_folder}})
                .find("is a file --dir " + d.string() + " writes (summary.json)"),
            std::string::npos);
  EXPECT_NE(refusal({{"--dir", d, PathRole::output_folder, {"*.png"}},
                     {"--events", d / "x.png", PathRole::output_new_folder}}),
            "");
  const auto in = dir.write("d/summary.json", "{}");
  EXPECT_NE(refusal({{"--in", in, PathRole::input}, {"--dir", d, PathRole::output_folder, {"summary.json"}}})
                .find("--dir " + d.string() + " writes summary.json over the --in input"),
            std::string::npos);
  EXPECT_NE(refusal({{"--a", d, PathRole::output_folder, {"*.png"}},
                     {"--b", d, PathRole::output_folder, {"summary.png"}}})
                .find("both write summary.png"),
            std::string::npos);
}

TEST(RunPaths, RefusesAFolderGivenAsAnInputFile) {
  TempDir dir;
  EXPECT_EQ(refusal({{"--in", dir.path(), PathRole::input}}),
            "--in " + dir.path().string() + ": is a folder, not a file");
}

}  // namespace
