#include "parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/core/threads.hpp"

namespace scoretrack::eval {

unsigned resolve_threads(unsigned threads) {
  return threads ? threads : std::max(1u, std::thread::hardware_concurrency());
}

void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& task) {
  if (count == 0) return;
  const unsigned n = std::max(1u, std::min<unsigned>(resolve_threads(threads), static_cast<unsigned>(count)));
  if (n == 1) {
    for (std::size_t i = 0; i < count; ++i) {
      throw_if_interrupted();
      task(i);
    }
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::atomic<bool> abandoned{false};  // a worker could not be started: the error goes out at once
  auto worker = [&] {
    for (std::size_t i; !abandoned && !interrupt_signal() && (i = next.fetch_add(1)) < count;) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  ThreadGroup pool("the evaluation's workers", [&] { abandoned = true; });
  pool.reserve(n - 1);
  for (unsigned t = 1; t < n; ++t) pool.start(worker);
  worker();
  pool.join();
  if (error) std::rethrow_exception(error);
  throw_if_interrupted();  // the workers stopped early
}

}  // namespace scoretrack::eval
