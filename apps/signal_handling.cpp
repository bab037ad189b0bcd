#include "signal_handling.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <ctime>

#include "python_script.hpp"
#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/core/threads.hpp"
#include "scoretrack/io/temp_file_registry.hpp"

namespace scoretrack::app {

SignalHandling::SignalHandling(double grace_seconds) : grace_seconds_(grace_seconds) {
  sigemptyset(&signals_);
  sigaddset(&signals_, SIGINT);
  sigaddset(&signals_, SIGTERM);
  sigaddset(&signals_, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &signals_, nullptr);
  waiter_ = start_thread("the signal handler", [this] { wait_for_signals(); });
}

SignalHandling::~SignalHandling() {
  // Wake the waiter with a signal addressed to it alone; it sees stopping_ and returns.
  stopping_ = true;
  pthread_kill(waiter_.native_handle(), SIGTERM);
  waiter_.join();
}

void SignalHandling::wait_for_signals() {
  int signal = 0;
  while (sigwait(&signals_, &signal) != 0) {
  }
  if (stopping_) return;
  request_interrupt(signal);

  // The grace period: main() normally returns long before it ends.
  timespec grace{};
  grace.tv_sec = static_cast<time_t>(grace_seconds_);
  grace.tv_nsec = static_cast<long>((grace_seconds_ - std::floor(grace_seconds_)) * 1e9);
  const int again = sigtimedwait(&signals_, nullptr, &grace);
  if (stopping_) return;
  (void)again;             // a second signal or the timeout: force the exit
  kill_running_scripts();  // first, so that no script writes into a folder removed below
  io::remove_registered_temp_files();
  _exit(128 + signal);
}

}  // namespace scoretrack::app
