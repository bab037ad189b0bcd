#pragma once
// Starting threads. std::thread reports a failure to start one (the system's limit on processes or
// threads, no memory for a stack) as a bare std::system_error ("Resource temporarily unavailable"), and a
// std::vector<std::thread> destroyed with joinable threads after such an exception ends the process with
// std::terminate. Every pool starts its threads through ThreadGroup, which words the failure and stops
// and joins what it had started before the error leaves.
#include <algorithm>
#include <functional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "scoretrack/core/error.hpp"

namespace scoretrack {

// The most threads a --threads or --jobs option may ask for: more than any machine we run on has
// cores, and few enough that a typo (--threads 100000) is refused before the system's limit is hit.
inline constexpr unsigned kMaxThreads = 256;

// The one-line error for a thread that could not be started, `running` others being up already.
inline Error thread_start_error(const std::string& what, std::size_t running, const std::system_error& e) {
  return Error(concat("cannot start a thread for ", what, " (", std::to_string(running),
                      " already running): ", e.what(), "; try fewer threads (--threads 1 / --jobs 1)"));
}

// std::thread(f), with a failure to start it thrown as thread_start_error naming `what`.
template <typename F>
std::thread start_thread(const std::string& what, F&& f, std::size_t running = 0) {
  try {
    return std::thread(std::forward<F>(f));
  } catch (const std::system_error& e) {
    throw thread_start_error(what, running, e);
  }
}

// Threads joined before the group goes. `stop` makes the started threads return (closes their queue,
// sets a flag); it runs before the join when the group is destroyed with threads still running, e.g.
// because starting the next one failed or the caller's own work threw.
class ThreadGroup {
 public:
  explicit ThreadGroup(std::string what, std::function<void()> stop = {})
      : what_(std::move(what)), stop_(std::move(stop)) {}
  ThreadGroup(const ThreadGroup&) = delete;
  ThreadGroup& operator=(const ThreadGroup&) = delete;
  ~ThreadGroup() {
    if (std::none_of(threads_.begin(), threads_.end(), [](const std::thread& t) { return t.joinable(); }))
      return;
    if (stop_) stop_();
    join();
  }

  template <typename F>
  void start(F&& f) {
    if (threads_.size() == threads_.capacity())
      threads_.reserve(std::max<std::size_t>(8, 2 * threads_.size()));
    threads_.push_back(start_thread(what_, std::forward<F>(f), threads_.size()));  // no reallocation
  }
  void reserve(std::size_t n) { threads_.reserve(n); }
  std::size_t size() const { return threads_.size(); }
  void join() {
    for (auto& t : threads_)
      if (t.joinable()) t.join();
  }

 private:
  std::string what_;
  std::function<void()> stop_;
  std::vector<std::thread> threads_;
};

}  // namespace scoretrack
