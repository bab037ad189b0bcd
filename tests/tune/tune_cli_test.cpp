// `scoretrack tune` end to end on a tiny simulated set: the tuned config is taken by `track --config`,
// records how it was made, and an interrupted tune resumes to the same result.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../e2e/cli.hpp"
#include "../io/test_files.hpp"

namespace {

namespace fs = std::filesystem;
using scoretrack::testing::CommandResult;
using scoretrack::testing::run_shell;
using scoretrack::testing::TempDir;

// scoretrack ARGS from a scratch folder: the tests' working directory, the build tree, holds the binary
// `scoretrack`, a regular file of the default --base preset's name.
CommandResult run(const std::string& args) {
  static const TempDir elsewhere;
  return run_shell("cd '" + elsewhere.path().string() + "' && " + SCORETRACK_BINARY + " " + args);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) ++n;
  return n;
}

class TuneCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const auto r =
        run("simulate --out " + data() +
            " --scenes 2 --seed 3 --samples-per-scene 12 --boxes-per-sample 60 " + "--detector noisy");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string data() { return (dir_->path() / "sim").string(); }
  static std::string tune_args(const fs::path& out) {
    return "tune --detections " + data() + "/detections.json --dataroot " + data() +
           " --split val --minutes 60 --max-rounds 1 --threads 2 --out " + out.string();
  }
  static TempDir* dir_;
  TempDir tmp_;
};
TempDir* TuneCli::dir_ = nullptr;

TEST_F(TuneCli, WritesAConfigTrackTakesWithARecordOfHowItWasMade) {
  const auto out = tmp_.path() / "tuned.json";
  const auto r = run(tune_args(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out.string() + ".tune-state.jsonl"));  // removed once finished
  const auto j = nlohmann::json::parse(slurp(out));
  ASSERT_TRUE(j.contains("tuned"));
  EXPECT_EQ(j["tuned"]["base"], "scoretrack");
  EXPECT_EQ(j["tracker"], "kalman");
  const double before = j["tuned"]["before"]["overall"], after = j["tuned"]["after"]["overall"];
  EXPECT_GE(after, before);  // the search never ends below where it started
  EXPECT_GT(j["tuned"]["evaluations"].get<int>(), 2);
  const auto tracks = (tmp_.path() / "tracks.json").string();
  const auto t = run("track --detections " + data() + "/detections.json --dataroot " + data() +
                     " --split val --config " + out.string() + " --output " + tracks);
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_TRUE(fs::exists(tracks));
}

TEST_F(TuneCli, AnInterruptedTuneResumesToTheSameConfig) {
  const auto whole = tmp_.path() / "whole.json";
  ASSERT_EQ(run(tune_args(whole)).exit_code, 0);

  const auto out = tmp_.path() / "resumed.json";
  const fs::path state = out.string() + ".tune-state.jsonl";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd = "cd '" + out.parent_path().string() + "' && exec " + SCORETRACK_BINARY + " -q " +
                            tune_args(out) + " 2>/dev/null";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Interrupted once a few evaluations are in the state file (the fingerprint line + 4).
  for (int i = 0; i < 6000 && lines_of(state) < 5; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_GE(lines_of(state), 5u) << "the tune wrote no state";
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  if (fs::exists(out)) GTEST_SKIP() << "the tune finished before the interruption";
  EXPECT_TRUE(fs::exists(state));
  const auto r = run(tune_args(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tune: resuming from"), std::string::npos) << r.output;
  auto a = nlohmann::json::parse(slurp(whole)), b = nlohmann::json::parse(slurp(out));
  EXPECT_GT(b["tuned"]["evaluations"].get<int>(), 0);
  for (auto* j : {&a, &b}) {
    j->erase("description");
    j->erase("tuned");
  }
  EXPECT_EQ(a, b);
}

TEST_F(TuneCli, TunesOnTheNamedScenesOfALargerFileWhenAskedToSkipTheOthers) {
  const auto out = tmp_.path() / "scenes.json";
  const std::string args = "tune --detections " + data() + "/detections.json --dataroot " + data() +
                           " --scenes scene-0003 --minutes 60 --max-rounds 1 --out " + out.string();
  auto r = run(args);
  EXPECT_EQ(r.exit_code, 3) << r.output;  // the other scene's detections
  EXPECT_NE(r.output.find("--ignore-extra-samples"), std::string::npos) << r.output;
  r = run(args + " --ignore-extra-samples --metric hota");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["tuned"]["metric"], "hota");
  EXPECT_EQ(j["tuned"]["scenes"], nlohmann::json::array({"scene-0003"}));
}

TEST_F(TuneCli, BadParametersAreRefusedBeforeAnyWork) {
  const auto out = tmp_.path() / "x.json";
  auto r = run(tune_args(out) + " --base cbmot-score");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("must be a Kalman tracker config"), std::string::npos) << r.output;
  r = run(tune_args(out) + " --metric mota");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(TuneCli, AnNloptSearchWritesAConfigTrackTakesAndRecordsItsMethod) {
  const auto out = tmp_.path() / "nlopt.json";
  const std::string args = "tune --detections " + data() + "/detections.json --dataroot " + data() +
                           " --split val --minutes 0.2 --threads 2 --out " + out.string();
  auto r = run(args + " --search sbplx --max-rounds 2");
  EXPECT_EQ(r.exit_code, 2) << r.output;  // no rounds to bound: refused, not ignored
  EXPECT_NE(r.output.find("--max-rounds bounds the coordinate search only"), std::string::npos) << r.output;
  r = run(args + " --search simplex");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--search must be coordinate, bobyqa, neldermead or sbplx"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = run(args + " --search bobyqa");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["tuned"]["search"], "bobyqa");
  EXPECT_GT(j["tuned"]["evaluations"].get<int>(), 2);  // the search ran beyond the base and the prior
  EXPECT_FALSE(fs::exists(out.string() + ".tune-state.jsonl"));
  EXPECT_GE(j["tuned"]["after"]["overall"].get<double>(), j["tuned"]["before"]["overall"].get<double>());
  const auto t =
      run("track --detections " + data() + "/detections.json --dataroot " + data() +
          " --split val --config " + out.string() + " --output " + (tmp_.path() / "t.json").string());
  EXPECT_EQ(t.exit_code, 0) << t.output;
}

// A folder of the scripts whose plot_detector_stats.py fails (standing in for a full disk).
fs::path failing_scripts(const fs::path& dir) {
  const auto scripts = dir / "scripts";
  fs::create_directories(scripts);
  for (const auto& e : fs::directory_iterator(fs::path(SCORETRACK_SOURCE_DIR) / "scripts"))
    if (e.path().extension() == ".py") fs::copy_file(e.path(), scripts / e.path().filename());
  std::ofstream(scripts / "plot_detector_stats.py", std::ios::trunc)
      << "import sys\nprint('boom', file=sys.stderr)\nsys.exit(1)\n";
  return scripts;
}

bool has_staging_folder(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().starts_with(".scoretrack-staging-")) return true;
  return false;
}

TEST_F(TuneCli, AFailingReportLeavesNeitherAHalfReportNorAReplacedOutAndTheRerunResumes) {
  const auto out = tmp_.path() / "f.json", report = tmp_.path() / "frep";
  const fs::path state = out.string() + ".tune-state.jsonl";
  std::ofstream(out) << "{\"old\":1}\n";
  const std::string scripts = "SCORETRACK_SCRIPTS_DIR=" + failing_scripts(tmp_.path()).string() + " ";
  auto r = run_shell("cd '" + tmp_.path().string() + "' && " + scripts + SCORETRACK_BINARY + " " +
                     tune_args(out) + " --report " + report.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto last = r.output.substr(r.output.rfind('\n', r.output.size() - 2) + 1);
  EXPECT_NE(last.find("tune --report " + report.string() + ": plot_detector_stats.py failed: boom"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(slurp(out), "{\"old\":1}\n");
  EXPECT_FALSE(fs::exists(report));
  EXPECT_FALSE(has_staging_folder(tmp_.path()));
  ASSERT_TRUE(fs::exists(state)) << "the evaluations of the failed run are kept for the rerun";

  // A damaged line in the middle of the state file is an error naming it, before anything is loaded.
  const auto kept = slurp(state);
  const auto second = kept.find('\n') + 1;
  std::ofstream(state, std::ios::trunc) << kept.substr(0, second) << "garbage\n" << kept.substr(second);
  r = run(tune_args(out));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(state.string() + ": line 2: not a state record"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("loading"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(out), "{\"old\":1}\n");
  // So is a record with a key given twice (nlohmann-json alone would keep the last value).
  std::ofstream(state, std::ios::trunc)
      << kept.substr(0, second) << "{\"seconds\": 1, " << kept.substr(second + 1);
  r = run(tune_args(out));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(state.string() + ": line 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'seconds' is given twice"), std::string::npos) << r.output;

  std::ofstream(state, std::ios::trunc) << kept;
  r = run(tune_args(out) + " --report " + report.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tune: resuming from"), std::string::npos) << r.output;
  EXPECT_TRUE(nlohmann::json::parse(slurp(out)).contains("tuned"));
  EXPECT_TRUE(fs::exists(report / "tune_report.md"));
  EXPECT_TRUE(fs::exists(report / "precision_vs_score.png"));
  EXPECT_FALSE(has_staging_folder(tmp_.path()));
}

TEST_F(TuneCli, AnOutThatTheReportWouldReplaceIsRefusedBeforeAnyWork) {
  const auto report = tmp_.path() / "rr";
  fs::create_directories(report);
  for (const auto& [out, rep] :
       std::vector<std::pair<fs::path, fs::path>>{{report / "tune_report.json", report},
                                                  {report / "errors_vs_range.png", report},
                                                  {tmp_.path() / "same", tmp_.path() / "same"},
                                                  {tmp_.path() / "t", tmp_.path() / "t" / "rep"}}) {
    const auto r = run(tune_args(out) + " --report " + rep.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("tune: --out " + out.string() + " and --report " + rep.string()),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("loading"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(fs::is_empty(report));
  EXPECT_FALSE(fs::exists(tmp_.path() / "t"));
  EXPECT_FALSE(fs::exists(tmp_.path() / "same"));
}

TEST_F(TuneCli, AStateFileThatCannotBeWrittenIsRefusedBeforeLoadingWithTheReason) {
  const auto out = tmp_.path() / "c.json";
  fs::create_directories(out.string() + ".tune-state.jsonl");
  const auto r = run(tune_args(out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("c.json.tune-state.jsonl: is a directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("loading"), std::string::npos) << r.output;
}

TEST_F(TuneCli, AStateFileOfDetectionsRewrittenInPlaceIsNotResumed) {
  // A copy of the detections, then the same bytes but one digit, with size and mtime restored.
  const auto det = tmp_.path() / "det.json";
  fs::copy_file(data() + "/detections.json", det);
  const auto out = tmp_.path() / "d.json";
  const std::string args = "tune --detections " + det.string() + " --dataroot " + data() +
                           " --split val --minutes 60 --max-rounds 1 --threads 2 --out " + out.string();
  const std::string scripts = "SCORETRACK_SCRIPTS_DIR=" + failing_scripts(tmp_.path()).string() + " ";
  auto r = run_shell("cd '" + tmp_.path().string() + "' && " + scripts + SCORETRACK_BINARY + " " + args +
                     " --report " + (tmp_.path() / "rep").string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  ASSERT_TRUE(fs::exists(out.string() + ".tune-state.jsonl"));
  const auto mtime = fs::last_write_time(det);
  auto text = slurp(det);
  const auto at = text.find("\"detection_score\": 0.") + 21;  // the first digit after the point
  text[at] = text[at] == '1' ? '2' : '1';
  std::ofstream(det, std::ios::binary | std::ios::trunc) << text;
  fs::last_write_time(det, mtime);
  r = run(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("belongs to other inputs or settings; starting afresh"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("resuming from"), std::string::npos) << r.output;
}

TEST_F(TuneCli, ASignalWhileTheReportIsDrawnPublishesNothing) {
  // A plot script that takes its time, so that the signal comes while it runs.
  const auto scripts = failing_scripts(tmp_.path());
  std::ofstream(scripts / "plot_detector_stats.py", std::ios::trunc)
      << "import pathlib, sys, time\npathlib.Path(sys.argv[2], 'started').touch()\ntime.sleep(3)\n";
  const auto out = tmp_.path() / "s.json", report = tmp_.path() / "srep";
  std::ofstream(out) << "{\"old\":1}\n";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd = "cd '" + tmp_.path().string() +
                            "' && SCORETRACK_SCRIPTS_DIR=" + scripts.string() + " exec " + SCORETRACK_BINARY +
                            " -q " + tune_args(out) + " --report " + report.string() + " 2>/dev/null";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // The script touches "started" in the staging folder it was given.
  const auto started = [&] {
    for (const auto& e : fs::directory_iterator(tmp_.path()))
      if (e.path().filename().string().starts_with(".scoretrack-staging-") &&
          fs::exists(e.path() / "started"))
        return true;
    return false;
  };
  for (int i = 0; i < 6000 && !started(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(started()) << "the plot script never ran";
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_EQ(slurp(out), "{\"old\":1}\n");
  EXPECT_FALSE(fs::exists(report));
  EXPECT_FALSE(has_staging_folder(tmp_.path()));
}

}  // namespace
