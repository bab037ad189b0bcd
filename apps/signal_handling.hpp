#pragma once
// SIGINT, SIGTERM and SIGHUP for the whole CLI, set up once in main() before any thread starts.
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <thread>

namespace scoretrack::app {

// Blocks the signals in the calling thread (and so in every thread started later) and waits for them on
// a thread of its own with sigwait(), where ordinary code may run: no async-signal-safety limits and no
// handler interrupting a write. On the first signal it records an interrupt request
// (scoretrack::request_interrupt); the library's long loops see it and unwind, their RAII owners remove
// temporary files, and main() exits with 128 + signal. If that takes longer than `grace_seconds`, or a
// second signal arrives, the thread removes every registered temporary file itself and calls _exit
// with the same code: a stuck run must still go when asked.
class SignalHandling {
 public:
  explicit SignalHandling(double grace_seconds = 5.0);
  SignalHandling(const SignalHandling&) = delete;
  SignalHandling& operator=(const SignalHandling&) = delete;
  ~SignalHandling();

 private:
  void wait_for_signals();

  sigset_t signals_;
  double grace_seconds_;
  std::atomic<bool> stopping_{false};
  std::thread waiter_;
};

}  // namespace scoretrack::app
