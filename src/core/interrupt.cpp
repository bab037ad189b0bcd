#include "scoretrack/core/interrupt.hpp"

#include <atomic>

namespace scoretrack {
namespace {

// The one piece of process-wide state interruption needs: a signal is addressed to the process, not
// to a call, and it must reach every loop on every thread (reader, tracker, sweep jobs, evaluation
// workers) without a token threaded through every library interface. A lock-free atomic int is
// async-signal-safe, so any form of signal delivery may set it.
std::atomic<int> g_interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

}  // namespace

void request_interrupt(int signal) noexcept {
  int none = 0;
  g_interrupt_signal.compare_exchange_strong(none, signal, std::memory_order_relaxed);
}

int interrupt_signal() noexcept {
  return g_interrupt_signal.load(std::memory_order_relaxed);
}

void clear_interrupt() noexcept {
  g_interrupt_signal.store(0, std::memory_order_relaxed);
}

}  // namespace scoretrack
