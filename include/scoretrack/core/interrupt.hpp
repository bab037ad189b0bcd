#pragma once
// Cooperative interruption of long runs. The CLI turns SIGINT/SIGTERM into request_interrupt(); long
// loops of the library call throw_if_interrupted() where unwinding is safe, so that the RAII owners of
// temporary files (io::AtomicFile, the writer threads) remove them on the way out.
#include <exception>

namespace scoretrack {

// Not an Error: nothing that handles bad input may swallow it; main() maps it to 128 + signal.
class Interrupted : public std::exception {
 public:
  explicit Interrupted(int signal) : signal_(signal) {}
  int signal() const { return signal_; }
  const char* what() const noexcept override { return "interrupted"; }

 private:
  int signal_;
};

// Records that `signal` asked the process to stop (the first request wins). Async-signal-safe.
void request_interrupt(int signal) noexcept;
// The signal of the pending request, 0 if none.
int interrupt_signal() noexcept;
// Forgets a request (tests that interrupt a run and then go on).
void clear_interrupt() noexcept;

inline void throw_if_interrupted() {
  if (const int s = interrupt_signal()) throw Interrupted(s);
}

}  // namespace scoretrack
