// Presets by name from any folder, the version, help and mistyped commands, through the real binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "../io/test_files.hpp"
#include "cli.hpp"

namespace {

namespace fs = std::filesystem;
using scoretrack::testing::CommandResult;
using scoretrack::testing::read_file;
using scoretrack::testing::run;
using scoretrack::testing::run_shell;
using scoretrack::testing::TempDir;

const fs::path kConfigs = fs::path(SCORETRACK_SOURCE_DIR) / "configs";

// scoretrack ARGS with `dir` as the working directory.
CommandResult run_in(const fs::path& dir, const std::string& args) {
  return run_shell("cd '" + dir.string() + "' && " + SCORETRACK_BINARY + " " + args);
}

std::vector<std::string> shipped_tracker_presets() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kConfigs)) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() == ".json" && !stem.starts_with("ois") && !stem.starts_with("tracking_") &&
        !stem.starts_with("sweep-"))
      names.push_back(stem);
  }
  return names;
}

TEST(Presets, ListsEveryShippedConfigWithItsKind) {
  const CommandResult r = run("presets");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& e : fs::directory_iterator(kConfigs)) {
    const std::string stem = e.path().stem().string();
    EXPECT_TRUE(std::regex_search(r.output, std::regex("(^|\n)" + stem + " +[a-z]"))) << stem << "\n"
                                                                                      << r.output;
  }
  EXPECT_TRUE(std::regex_search(r.output, std::regex("\nscoretrack +tracker +The project's tracker")))
      << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("\nois-clean +persist ")));
  EXPECT_TRUE(std::regex_search(r.output, std::regex("\ntracking_nips_2019 +eval ")));
}

TEST(Presets, PrintsAPresetsFileByName) {
  const CommandResult r = run("presets scoretrack");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, read_file(kConfigs / "scoretrack.json"));
  const CommandResult bad = run("presets scoretrak");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("no preset named 'scoretrak'"), std::string::npos) << bad.output;
}

TEST(Presets, EveryTrackerPresetByNameFromAnyFolderEqualsItsFile) {
  TempDir elsewhere;
  const auto names = shipped_tracker_presets();
  ASSERT_GE(names.size(), 6u);
  // The learned score update's presets take the network as a parameter.
  const std::string model =
      " --score-model " + std::string(SCORETRACK_SOURCE_DIR) + "/tests/tracking/data/score_model_small.json";
  for (const auto& name : names) {
    const bool learned = read_file(kConfigs / (name + ".json")).find("\"learned\"") != std::string::npos;
    const std::string extra = learned ? model : "";
    const CommandResult by_name =
        run_in(elsewhere.path(), "track --config " + name + extra + " --dump-config");
    const CommandResult by_file =
        run("track --config " + (kConfigs / (name + ".json")).string() + extra + " --dump-config");
    ASSERT_EQ(by_file.exit_code, 0) << name << ": " << by_file.output;
    ASSERT_EQ(by_name.exit_code, 0) << name << ": " << by_name.output;
    EXPECT_EQ(by_name.output, by_file.output) << name;
  }
}

TEST(Presets, AFolderOfAPresetsNameIsNotAConfig) {
  TempDir dir;
  fs::create_directory(dir.path() / "scoretrack");
  const CommandResult r = run_in(dir.path(), "track --config scoretrack --dump-config");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output,
            run("track --config " + (kConfigs / "scoretrack.json").string() + " --dump-config").output);
  // A folder that is no preset's name is named as a folder.
  fs::create_directory(dir.path() / "mine");
  const CommandResult folder = run_in(dir.path(), "track --config mine --dump-config");
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_NE(folder.output.find("mine: is a folder, not a file, and no preset; the tracker presets are"),
            std::string::npos)
      << folder.output;
}

TEST(Presets, ARegularFileOfAPresetsNameIsTakenInstead) {
  TempDir dir;
  dir.write("scoretrack", R"({"preset": "cbmot-score", "decay": 0.35})");
  const CommandResult r = run_in(dir.path(), "track --config scoretrack --dump-config");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_EQ(j["decay"], 0.35);
  EXPECT_NE(r.output.find("names both a file and a preset"), std::string::npos);
  EXPECT_FALSE(j.contains("tracker"));  // the point tracker of cbmot-score, not the Kalman preset
}

TEST(Presets, AnUnknownNameListsThePresetsOfItsKind) {
  const CommandResult r = run("track --config scoretrak --dump-config");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("scoretrak: no such file and no such preset; the tracker presets are "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("scoretrack-fusion"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("ois-clean"), std::string::npos) << r.output;  // not a tracker preset
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(Presets, AConfigFileMayStartFromAnyShippedPreset) {
  TempDir dir;
  const auto file = dir.write("mine.json", R"({"preset": "scoretrack", "decay": 0.25})");
  const CommandResult r = run("track --config " + file.string() + " --dump-config");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto mine = nlohmann::json::parse(r.output);
  // (not run(): the tests' working directory is the build tree, which holds a file named scoretrack)
  const CommandResult p = run_in(dir.path(), "track --config scoretrack --dump-config");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  auto preset = nlohmann::json::parse(p.output);
  EXPECT_EQ(mine["decay"], 0.25);
  mine.erase("decay");
  preset.erase("decay");
  EXPECT_EQ(mine, preset);
}

TEST(Version, PrintsTheVersionTheCommitTheBuildTypeAndTheLibraries) {
  for (const char* flag : {"--version", "-V"}) {
    const CommandResult r = run(flag);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::regex_search(
        r.output, std::regex(R"(^scoretrack \d+\.\d+\.\d+ \(commit [0-9a-z-]+, \w+ build; simdjson \d)")))
        << r.output;
    EXPECT_NE(r.output.find("nlohmann-json "), std::string::npos);
    EXPECT_NE(r.output.find("spdlog "), std::string::npos);
  }
}

TEST(Help, ListsTheCommandsAndWithANameThatCommandsOptions) {
  const CommandResult all = run("help");
  ASSERT_EQ(all.exit_code, 0) << all.output;
  for (const char* c : {"track", "eval", "sweep", "fuse", "persist", "presets", "simulate"})
    EXPECT_NE(all.output.find(c), std::string::npos) << c;
  const CommandResult track = run("help track");
  ASSERT_EQ(track.exit_code, 0) << track.output;
  EXPECT_NE(track.output.find("--detections"), std::string::npos) << track.output;
  EXPECT_EQ(track.output.find("--results"), std::string::npos);  // eval's, not track's
  const CommandResult bad = run("help evl");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("unknown command 'evl'; did you mean 'eval'?"), std::string::npos) << bad.output;
}

TEST(UnknownCommand, IsNamedWithTheNearestRealOne) {
  const CommandResult r = run("trak --detections x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown command 'trak'; did you mean 'track'?"), std::string::npos) << r.output;
  const CommandResult after_flag = run("-q swep");
  EXPECT_NE(after_flag.output.find("did you mean 'sweep'?"), std::string::npos) << after_flag.output;
  // Nothing near: no suggestion.
  const CommandResult far = run("frobnicate");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_NE(far.output.find("unknown command 'frobnicate' (scoretrack help"), std::string::npos)
      << far.output;
}

TEST(Completion, TheBashScriptIsValidAndKnowsEveryCommandsOptions) {
  TempDir dir;
  const CommandResult r = run("completion bash");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto script = dir.write("completion.bash", r.output);
  const CommandResult syntax = run_shell("bash -n " + script.string());
  EXPECT_EQ(syntax.exit_code, 0) << syntax.output;
  // Completing `scoretrack track --det` in bash itself.
  const CommandResult complete = run_shell(
      "bash -c 'source " + script.string() +
      "; COMP_WORDS=(scoretrack track --det); COMP_CWORD=2; _scoretrack; echo \"${COMPREPLY[*]}\"'");
  EXPECT_NE(complete.output.find("--detections"), std::string::npos) << complete.output;
  const CommandResult preset =
      run_shell("cd " + dir.path().string() + " && bash -c 'source " + script.string() +
                "; COMP_WORDS=(scoretrack track --config scoretrack-f); COMP_CWORD=3; _scoretrack; echo "
                "\"${COMPREPLY[*]}\"'");
  EXPECT_NE(preset.output.find("scoretrack-fusion"), std::string::npos) << preset.output;
}

// What `scoretrack WORDS... CUR<TAB>` offers, run in an empty folder (no file names).
std::string completions(const fs::path& script, const fs::path& dir, const std::string& words, int cword) {
  return run_shell("cd " + dir.string() + " && bash -c 'source " + script.string() + "; COMP_WORDS=(" +
                   words + "); COMP_CWORD=" + std::to_string(cword) +
                   "; _scoretrack; echo \"${COMPREPLY[*]}\"'")
      .output;
}

TEST(Completion, OffersOnlyWhatTheCommandTakes) {
  TempDir dir;
  const CommandResult r = run("completion bash");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto script = dir.write("completion.bash", r.output);
  fs::create_directories(dir.path() / "empty");
  const auto empty = dir.path() / "empty";
  // sweep merge refuses sweep's own options: only its own are offered.
  std::string got = completions(script, empty, "scoretrack sweep merge --", 3);
  EXPECT_NE(got.find("--out"), std::string::npos) << got;
  EXPECT_EQ(got.find("--jobs"), std::string::npos) << got;
  EXPECT_EQ(got.find("--per-class"), std::string::npos) << got;
  got = completions(script, empty, "scoretrack sweep m", 2);
  EXPECT_NE(got.find("merge"), std::string::npos) << got;
  // The presets of the kind the option reads.
  got = completions(script, empty, "scoretrack track --config \"\"", 3);
  EXPECT_NE(got.find("cbmot-score"), std::string::npos) << got;
  EXPECT_EQ(got.find("tracking_nips_2019"), std::string::npos) << got;
  EXPECT_EQ(got.find("ois"), std::string::npos) << got;
  EXPECT_EQ(got.find("sweep-example"), std::string::npos) << got;
  got = completions(script, empty, "scoretrack eval --config \"\"", 3);
  EXPECT_NE(got.find("tracking_nips_2019"), std::string::npos) << got;
  EXPECT_EQ(got.find("cbmot-score"), std::string::npos) << got;
  // Fixed values, not file names.
  std::ofstream(empty / "a_file") << "x";
  got = completions(script, empty, "scoretrack track --score-update \"\"", 3);
  EXPECT_NE(got.find("learned"), std::string::npos) << got;
  EXPECT_EQ(got.find("a_file"), std::string::npos) << got;
  got = completions(script, empty, "scoretrack tune --metric \"\"", 3);
  EXPECT_EQ(got, "amota hota\n") << got;
  got = completions(script, empty, "scoretrack learn-update --method \"\"", 3);
  EXPECT_EQ(got, "network isotonic\n") << got;
}

}  // namespace
