#pragma once
// Runs the scoretrack binary the way a user does and captures what it prints.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace scoretrack::testing {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line.
inline CommandResult run_shell(const std::string& command_line) {
  const std::string cmd = command_line + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// Runs scoretrack with the given arguments.
inline CommandResult run(const std::string& args) {
  return run_shell(std::string(SCORETRACK_BINARY) + " " + args);
}

// `args` with every "@" replaced by `folder`: command lines written against a test's scratch folder.
inline std::string with_folder(std::string args, const std::string& folder) {
  for (std::size_t at = args.find('@'); at != std::string::npos; at = args.find('@', at + folder.size()))
    args.replace(at, 1, folder);
  return args;
}

}  // namespace scoretrack::testing
