#include "python_script.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/interrupt.hpp"

extern char** environ;

namespace scoretrack::app {
namespace {

constexpr const char* kInstall = "apt-get install python3-matplotlib";

// Process groups of the scripts running now, for the signal thread's forced exit (kill_running_scripts).
std::mutex running_mutex;
std::vector<pid_t> running_groups;

struct RunningGroup {
  explicit RunningGroup(pid_t pid) : pid(pid) {
    const std::lock_guard lock(running_mutex);
    running_groups.push_back(pid);
  }
  ~RunningGroup() {
    const std::lock_guard lock(running_mutex);
    std::erase(running_groups, pid);
  }
  RunningGroup(const RunningGroup&) = delete;
  RunningGroup& operator=(const RunningGroup&) = delete;
  pid_t pid;
};

bool reaped(pid_t pid, int& status) {
  const pid_t r = ::waitpid(pid, &status, WNOHANG);
  return r == pid || (r < 0 && errno != EINTR);
}

// SIGTERM to the script's whole group (python and whatever it started), SIGKILL if it is still there
// after a second, then SIGKILL to stragglers of the group once the script itself has gone.
void terminate_group(pid_t pid) {
  ::kill(-pid, SIGTERM);
  int status = 0;
  bool gone = false;
  for (int i = 0; i < 100 && !(gone = reaped(pid, status)); ++i) ::usleep(10000);
  ::kill(-pid, SIGKILL);
  if (!gone) ::waitpid(pid, &status, 0);
}

// Exit status of the program, -1 when it cannot be started. With `stderr_fd`, its stderr goes there.
// The child gets a process group of its own and the default dispositions and an empty mask for the
// signals that main() blocks (a blocked mask is inherited through exec: the script would ignore SIGTERM),
// so that a signal to us can stop it with its children. A terminal's Ctrl-C reaches our group only; the
// wait below passes it on. Throws Interrupted once the script is gone when a signal asked us to stop.
int spawn(const std::vector<std::string>& argv, bool silent, int stderr_fd = -1) {
  throw_if_interrupted();  // no script is started for a run already asked to stop
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (silent) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  if (stderr_fd >= 0) posix_spawn_file_actions_adddup2(&actions, stderr_fd, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  sigset_t ours;
  sigemptyset(&ours);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&ours, s);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &ours);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) return -1;
  const RunningGroup running(pid);
  int status = 0;
  while (!reaped(pid, status)) {
    if (const int s = interrupt_signal()) {
      terminate_group(pid);
      throw Interrupted(s);
    }
    ::usleep(10000);
  }
  throw_if_interrupted();  // the script ended on its own, but nothing of the run may be published now
  if (!WIFEXITED(status)) return -1;
  const int code = WEXITSTATUS(status);
  return code == 127 ? -1 : code;
}

}  // namespace

std::string python_interpreter() {
  if (const char* p = std::getenv("SCORETRACK_PYTHON"); p && *p) return p;
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

std::filesystem::path find_script(const std::string& name) {
  std::vector<std::filesystem::path> dirs;
  if (const char* d = std::getenv("SCORETRACK_SCRIPTS_DIR"); d && *d) dirs.emplace_back(d);
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path().parent_path() / "share" / "scoretrack" / "scripts");  // installed
    dirs.push_back(exe.parent_path().parent_path() / "scripts");  // build trees inside the checkout
    dirs.push_back(exe.parent_path() / "scripts");
  }
  for (const auto& d : dirs) {
    if (std::filesystem::is_regular_file(d / name)) return d / name;
  }
  throw Error(name +
              " not found in PREFIX/share/scoretrack/scripts or scripts/ beside the executable; set "
              "SCORETRACK_SCRIPTS_DIR to the folder that holds it");
}

void require_matplotlib(const std::string& what) {
  const std::string python = python_interpreter();
  const int rc = spawn({python, "-c", "import matplotlib"}, true);
  if (rc == -1)
    throw Error(what + ": " + python +
                " not found; install it with: apt-get install python3 python3-matplotlib");
  if (rc != 0) {
    // The advice follows the interpreter rule: Debian's package only helps Debian's interpreter.
    const std::string how =
        python == "/usr/bin/python3"
            ? std::string(kInstall)
            : python + " -m pip install matplotlib, or set SCORETRACK_PYTHON to an " +
                  "interpreter that has it (unset, /usr/bin/python3 is used, for which: " + kInstall + ")";
    throw Error(what + ": matplotlib is missing for " + python + "; install it with: " + how);
  }
}

void run_python_script(const std::filesystem::path& script, const std::vector<std::string>& args,
                       const std::string& what) {
  std::vector<std::string> argv = {python_interpreter(), script.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  // The script's stderr is kept: on failure its last line (the reason, e.g. the OSError of a full disk)
  // ends our one-line error instead of a traceback followed by an exit status.
  const int err = ::memfd_create("scoretrack-script-stderr", MFD_CLOEXEC);
  const std::unique_ptr<const int, void (*)(const int*)> close_err(&err, [](const int* fd) {
    if (*fd >= 0) ::close(*fd);
  });
  const int rc = spawn(argv, false, err);
  std::string text;
  if (err >= 0) {
    char buf[4096];
    ::lseek(err, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(err, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  }
  if (rc == 0) {
    if (!text.empty()) std::fputs(text.c_str(), stderr);  // its warnings, as before
    return;
  }
  if (!text.empty()) spdlog::debug("{} stderr:\n{}", script.filename().string(), text);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const auto nl = text.rfind('\n');
  const std::string last = nl == std::string::npos ? text : text.substr(nl + 1);
  throw Error(what + ": " + script.filename().string() + " failed" +
              (last.empty() ? " (exit status " + std::to_string(rc) + ")" : ": " + excerpt(last, 300)));
}

void kill_running_scripts() noexcept {
  const std::lock_guard lock(running_mutex);
  for (const pid_t pid : running_groups) ::kill(-pid, SIGKILL);
}

}  // namespace scoretrack::app
