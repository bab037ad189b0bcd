#pragma once
// The plotting commands draw with matplotlib scripts from scripts/ (never a plotting library in C++):
// finding the interpreter and the script, checking matplotlib, and running it.
#include <filesystem>
#include <string>
#include <vector>

namespace scoretrack::app {

// $SCORETRACK_PYTHON, else /usr/bin/python3 (Debian's python3-matplotlib belongs to it), else python3.
std::string python_interpreter();

// scripts/NAME: $SCORETRACK_SCRIPTS_DIR, else ../share/scoretrack/scripts next to the executable (the
// installed layout: cmake --install, the .deb, pip), else ../scripts or ./scripts (build trees inside the
// repository). Throws Error when none exists.
std::filesystem::path find_script(const std::string& name);

// Throws Error with the install command when the interpreter is missing or cannot import matplotlib.
void require_matplotlib(const std::string& what);

// Runs `python script args...` (inheriting stdout and stderr); throws Error naming `what` on failure.
// A signal to us (scoretrack::interrupt_signal) stops the script's whole process group within about a
// second and throws Interrupted, also when the script ended on its own meanwhile: the caller publishes
// nothing of an interrupted run.
void run_python_script(const std::filesystem::path& script, const std::vector<std::string>& args,
                       const std::string& what);

// SIGKILL to the process group of every script still running: the signal thread's forced exit, which
// must not leave a script drawing into a staging folder after we are gone.
void kill_running_scripts() noexcept;

}  // namespace scoretrack::app
