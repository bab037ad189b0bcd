// Signals sent to a running scoretrack: SIGTERM and SIGINT remove every temporary file and exit with
// 128 + signal; SIGKILL leaves nothing because outputs are unnamed (O_TMPFILE) until complete; an
// interrupted sweep keeps its finished rows and resumes from them.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "cli.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

enum class TempMode { anonymous, named };

// A scoretrack process with stdout and stderr in a log file.
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& log, TempMode mode) : log_(log) {
    std::vector<std::string> argv_storage{SCORETRACK_BINARY};
    argv_storage.insert(argv_storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_storage) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      if (mode == TempMode::named) ::setenv("SCORETRACK_TMPFILE", "named", 1);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  pid_t pid() const { return pid_; }
  void signal(int sig) const { ::kill(pid_, sig); }
  bool running() {
    if (reaped_) return false;
    const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
    if (r == pid_) reaped_ = true;
    return !reaped_;
  }
  // The wait status once the process has ended (it is killed after `timeout`).
  int wait(std::chrono::seconds timeout = 60s) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (running() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(10ms);
    if (running()) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status_, 0);
      reaped_ = true;
      ADD_FAILURE() << "process did not end in time";
    }
    return status_;
  }
  std::string log() const {
    std::ifstream in(log_);
    return {std::istreambuf_iterator<char>(in), {}};
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
};

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout = 60000ms) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

bool has_named_temp(const fs::path& dir) {
  for (const auto& n : names_in(dir))
    if (n.find(".tmp-") != std::string::npos) return true;
  return false;
}

// Whether `pid` holds an unnamed O_TMPFILE file of `dir` open (its fd links read "DIR/#INODE (deleted)").
bool has_anonymous_temp(pid_t pid, const fs::path& dir) {
  std::error_code ec;
  const std::string prefix = fs::canonical(dir).string() + "/#";
  for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const auto target = fs::read_symlink(e.path(), ec);
    if (!ec && target.string().rfind(prefix, 0) == 0) return true;
  }
  return false;
}

// Whether `pid` is ready for `sig`: the CLI blocks SIGINT/SIGTERM in every thread and takes them with
// sigwait() (the SigBlk mask of /proc/PID/status); before that, the signal would end the process with the
// kernel's default action instead of our clean-up.
bool handles(pid_t pid, int sig) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("SigBlk:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1U;
  }
  return false;
}

std::size_t count_lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

// A simulated set large enough that track, eval and simulate are still at work a moment after they
// start, even unoptimised and under the sanitizers; made once for the whole suite.
class Interrupt : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = fs::temp_directory_path() / ("scoretrack-interrupt-" + std::to_string(::getpid()));
    fs::remove_all(data_);
    const auto r = scoretrack::testing::run("simulate -q --out " + data_.string() +
                                            " --scenes 12 --seed 3 --boxes-per-sample 500");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto t =
        scoretrack::testing::run("track -q --detections " + (data_ / "detections.json").string() +
                                 " --frames " + (data_ / "frames_meta.json").string() +
                                 " --config centerpoint --output " + (data_ / "tracks.json").string());
    ASSERT_EQ(t.exit_code, 0) << t.output;
  }
  static void TearDownTestSuite() { fs::remove_all(data_); }

  void SetUp() override {
    out_ = data_ / ("out-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(out_);
    fs::create_directories(out_);
  }

  std::vector<std::string> track_args() const {
    return {"track",
            "--detections",
            (data_ / "detections.json").string(),
            "--frames",
            (data_ / "frames_meta.json").string(),
            "--config",
            "cbmot-score",
            "--output",
            (out_ / "tracks.json").string()};
  }

  static inline fs::path data_;
  fs::path out_;
};

TEST_F(Interrupt, SigtermDuringTrackRemovesTheNamedTemporaryFileAndExits143) {
  Child p(track_args(), data_ / "track-term.log", TempMode::named);
  ASSERT_TRUE(wait_until([&] { return has_named_temp(out_) || !p.running(); }));
  ASSERT_TRUE(p.running()) << "track ended before it could be interrupted:\n" << p.log();
  std::this_thread::sleep_for(200ms);  // well into reading and writing
  p.signal(SIGTERM);
  const int status = p.wait();
  ASSERT_TRUE(WIFEXITED(status)) << p.log();
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << p.log();
  EXPECT_TRUE(names_in(out_).empty()) << p.log();
  EXPECT_NE(p.log().find("interrupted by SIGTERM"), std::string::npos) << p.log();
}

TEST_F(Interrupt, SigintDuringTrackLeavesNothingAndExits130) {
  Child p(track_args(), data_ / "track-int.log", TempMode::anonymous);
  ASSERT_TRUE(wait_until([&] { return has_anonymous_temp(p.pid(), out_) || !p.running(); }));
  ASSERT_TRUE(p.running()) << "track ended before it could be interrupted:\n" << p.log();
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(names_in(out_).empty()) << "the output has no name while it is written";
  p.signal(SIGINT);
  const int status = p.wait();
  ASSERT_TRUE(WIFEXITED(status)) << p.log();
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << p.log();
  EXPECT_TRUE(names_in(out_).empty()) << p.log();
}

TEST_F(Interrupt, SigkillDuringTrackLeavesNoFileBecauseTheOutputIsUnnamed) {
  Child p(track_args(), data_ / "track-kill.log", TempMode::anonymous);
  ASSERT_TRUE(wait_until([&] { return has_anonymous_temp(p.pid(), out_) || !p.running(); }));
  ASSERT_TRUE(p.running()) << "track ended before it could be killed:\n" << p.log();
  std::this_thread::sleep_for(300ms);
  p.signal(SIGKILL);
  const int status = p.wait();
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  EXPECT_TRUE(names_in(out_).empty());
}

TEST_F(Interrupt, SigtermDuringEvalLeavesNoOutputAndExits143) {
  Child p({"eval", "--results", (data_ / "tracks.json").string(), "--dataroot", data_.string(), "--split",
           "val", "--output-dir", out_.string()},
          data_ / "eval-term.log", TempMode::named);
  ASSERT_TRUE(wait_until([&] { return handles(p.pid(), SIGTERM) || !p.running(); }));
  ASSERT_TRUE(p.running()) << "eval ended before it could be interrupted:\n" << p.log();
  p.signal(SIGTERM);
  const int status = p.wait();
  ASSERT_TRUE(WIFEXITED(status)) << p.log();
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << p.log();
  EXPECT_TRUE(names_in(out_).empty()) << p.log();
}

TEST_F(Interrupt, SigintDuringSimulateRemovesEveryTemporaryFileAndExits130) {
  Child p({"simulate", "--out", out_.string(), "--scenes", "12", "--seed", "4", "--boxes-per-sample", "500"},
          data_ / "simulate-int.log", TempMode::named);
  ASSERT_TRUE(wait_until([&] { return has_named_temp(out_) || !p.running(); }));
  ASSERT_TRUE(p.running()) << "simulate ended before it could be interrupted:\n" << p.log();
  std::this_thread::sleep_for(200ms);
  p.signal(SIGINT);
  const int status = p.wait();
  ASSERT_TRUE(WIFEXITED(status)) << p.log();
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << p.log();
  EXPECT_FALSE(has_named_temp(out_)) << p.log();
  // Every file is committed at the end: none of them may exist, complete or not.
  for (const auto& n : names_in(out_)) EXPECT_TRUE(fs::is_directory(out_ / n) || n.empty()) << n;
  EXPECT_FALSE(fs::exists(out_ / "detections.json"));
  EXPECT_FALSE(fs::exists(out_ / "frames_meta.json"));
}

TEST_F(Interrupt, SigtermDuringSweepKeepsFinishedRowsAndTheRerunResumes) {
  const std::string root = SCORETRACK_SOURCE_DIR;
  const std::vector<std::string> args = {"sweep",
                                         "--detections",
                                         root + "/data_samples/detections.json",
                                         "--dataroot",
                                         root + "/data_samples",
                                         "--config",
                                         "cbmot-score",
                                         "--grid",
                                         "decay=0:0.199:0.001",
                                         "--jobs",
                                         "2",
                                         "--checkpoint-every",
                                         "0.05",
                                         "--out",
                                         out_.string()};
  constexpr std::size_t kConfigs = 200;
  {
    Child p(args, data_ / "sweep-term.log", TempMode::named);
    // Interrupt once some configurations have finished but not all.
    ASSERT_TRUE(wait_until(
        [&] {
          return (fs::exists(out_ / "results.jsonl") && count_lines(out_ / "results.jsonl") >= 1) ||
                 !p.running();
        },
        300000ms));
    ASSERT_TRUE(p.running()) << "sweep ended before it could be interrupted:\n" << p.log();
    p.signal(SIGTERM);
    const int status = p.wait();
    ASSERT_TRUE(WIFEXITED(status)) << p.log();
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << p.log();
  }
  EXPECT_FALSE(has_named_temp(out_));
  const std::size_t kept = count_lines(out_ / "results.jsonl");
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, kConfigs);
  EXPECT_EQ(count_lines(out_ / "results.csv"), kept + 1);  // header

  Child again(args, data_ / "sweep-resume.log", TempMode::anonymous);
  const int status = again.wait();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << again.log();
  EXPECT_NE(again.log().find(std::to_string(kept) + " already done, " + std::to_string(kConfigs - kept) +
                             " to run"),
            std::string::npos)
      << again.log();
  EXPECT_EQ(count_lines(out_ / "results.jsonl"), kConfigs);
}

TEST_F(Interrupt, SigtermDuringLearnUpdateStopsWithinAnEpochAndLeavesNothing) {
  const std::string pairs =
      std::string(SCORETRACK_SOURCE_DIR) + "/tests/e2e/data/cbmot_train_data_2input.json";
  Child p({"learn-update", "--pairs", pairs, "--out", (out_ / "m.json").string(), "--threads", "1"},
          data_ / "learn-term.log", TempMode::named);
  // Training has started (the 1051 default epochs take far longer than this test waits).
  ASSERT_TRUE(wait_until([&] { return p.log().find("epoch 0:") != std::string::npos || !p.running(); }));
  ASSERT_TRUE(p.running()) << "learn-update ended before it could be interrupted:\n" << p.log();
  const auto t0 = std::chrono::steady_clock::now();
  p.signal(SIGTERM);
  const int status = p.wait();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status)) << p.log();
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << p.log();
  EXPECT_LT(seconds, 2.0) << "stopped by the 5-s watchdog, not by the training loop:\n" << p.log();
  EXPECT_NE(p.log().find("interrupted by SIGTERM"), std::string::npos) << p.log();
  EXPECT_TRUE(names_in(out_).empty()) << p.log();
}

// A stand-in for a plotting script that records its pid and then draws for a minute, and an interpreter
// that reports matplotlib as present and runs it with python3.
void write_slow_script(const fs::path& scripts, const std::string& name, const fs::path& pid_file) {
  fs::create_directories(scripts);
  std::ofstream(scripts / name) << "import os, time\nopen(" << pid_file
                                << ", 'w').write(str(os.getpid()))\ntime.sleep(60)\n";
  std::ofstream(scripts / "python")
      << "#!/bin/sh\nif [ \"$1\" = -c ]; then exit 0; fi\nexec python3 \"$@\"\n";
  fs::permissions(scripts / "python", fs::perms::owner_all);
  ::setenv("SCORETRACK_PYTHON", (scripts / "python").c_str(), 1);
  ::setenv("SCORETRACK_SCRIPTS_DIR", scripts.c_str(), 1);
}

pid_t read_pid(const fs::path& pid_file) {
  std::ifstream in(pid_file);
  pid_t pid = 0;
  in >> pid;
  return pid;
}

// Sends `sig` once the slow script runs; the script must be gone and scoretrack must have exited with
// 128 + sig within a couple of seconds (not the 5-s forced exit), leaving nothing in `out`.
void expect_prompt_stop_of_the_script(Child& p, const fs::path& pid_file, int sig, const fs::path& out) {
  ASSERT_TRUE(wait_until([&] { return read_pid(pid_file) > 0 || !p.running(); }));
  ASSERT_TRUE(p.running()) << "ended before the script ran:\n" << p.log();
  const pid_t script = read_pid(pid_file);
  const auto start = std::chrono::steady_clock::now();
  p.signal(sig);
  const int status = p.wait();
  const auto took = std::chrono::steady_clock::now() - start;
  ::unsetenv("SCORETRACK_PYTHON");
  ::unsetenv("SCORETRACK_SCRIPTS_DIR");
  ASSERT_TRUE(WIFEXITED(status)) << p.log();
  EXPECT_EQ(WEXITSTATUS(status), 128 + sig) << p.log();
  EXPECT_LT(took, 3s) << p.log();
  EXPECT_NE(p.log().find("interrupted by SIG"), std::string::npos) << p.log();
  EXPECT_TRUE(wait_until([&] { return ::kill(script, 0) != 0; }, 2000ms)) << "the script still runs";
  EXPECT_TRUE(names_in(out).empty()) << p.log();  // no staging folder, no output under a final name
}

TEST_F(Interrupt, SigtermWhileTheCurveScriptRunsStopsItAndPublishesNothing) {
  const auto pid_file = data_ / "curves-term.pid";
  fs::remove(pid_file);
  write_slow_script(data_ / "slow-curves", "render_curves.py", pid_file);
  Child p(
      {"eval", "--results", (data_ / "tracks.json").string(), "--dataroot", data_.string(), "--split", "val",
       "--output-dir", (out_ / "ev").string(), "--render-curves", (out_ / "ev" / "curves").string()},
      data_ / "curves-term.log", TempMode::named);
  expect_prompt_stop_of_the_script(p, pid_file, SIGTERM, out_);
}

TEST_F(Interrupt, SigintWhileTheRenderScriptRunsStopsItAndRemovesTheStagingFolder) {
  const std::string root = SCORETRACK_SOURCE_DIR;
  const auto tracks = data_ / "sample-tracks.json";
  const auto t = scoretrack::testing::run(
      "track -q --detections " + root + "/data_samples/detections.json --dataroot " + root +
      "/data_samples --split val --config cbmot-score --output " + tracks.string());
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const auto pid_file = data_ / "render-int.pid";
  fs::remove(pid_file);
  write_slow_script(data_ / "slow-render", "render_scene.py", pid_file);
  Child p({"render", "--results", tracks.string(), "--dataroot", root + "/data_samples", "--scene",
           "scene-0003", "--out", (out_ / "pictures").string()},
          data_ / "render-int.log", TempMode::named);
  expect_prompt_stop_of_the_script(p, pid_file, SIGINT, out_);
}

}  // namespace
