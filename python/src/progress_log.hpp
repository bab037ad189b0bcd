#pragma once
// Progress of long runs as log lines (Python's logging shows them): at most one every few seconds.
#include <spdlog/spdlog.h>

#include <chrono>
#include <string>

namespace scoretrack::python {

class ProgressLog {
 public:
  explicit ProgressLog(std::string label, double interval_seconds = 5.0)
      : label_(std::move(label)),
        interval_(interval_seconds),
        start_(std::chrono::steady_clock::now()),
        last_(start_) {}

  void update(std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done != total && std::chrono::duration<double>(now - last_).count() < interval_) return;
    if (done == total && std::chrono::duration<double>(now - start_).count() < interval_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = done ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    spdlog::info("{}: {}/{} ({:.1f} s, ETA {:.1f} s)", label_, done, total, elapsed, eta);
  }

 private:
  std::string label_;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace scoretrack::python
