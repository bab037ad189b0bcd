#include "python_script.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"

extern char** environ;

namespace scoretrack::app {
namespace {

constexpr const char* kInstall = "apt-get install python3-matplotlib";

// Exit status of the program, -1 when it cannot be started. With `stderr_fd`, its stderr goes there.
int spawn(const std::vector<std::string>& argv, bool silent, int stderr_fd = -1) {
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
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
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
  const int rc = spawn(argv, false, err);
  std::string text;
  if (err >= 0) {
    char buf[4096];
    ::lseek(err, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(err, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
    ::close(err);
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

}  // namespace scoretrack::app
