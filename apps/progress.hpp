#pragma once
// A one-line progress display on a terminal; silent when stderr is not a terminal or logging is quiet.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace scoretrack::app {

class Progress {
 public:
  explicit Progress(std::string label)
      : label_(std::move(label)),
        enabled_(::isatty(STDERR_FILENO) && spdlog::get_level() <= spdlog::level::info),
        start_(std::chrono::steady_clock::now()) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() {
    if (enabled_ && shown_) std::fprintf(stderr, "\r\033[K");
  }

  void update(std::size_t done, std::size_t total) {
    if (!enabled_ || total == 0) return;
    const int percent = static_cast<int>(100 * done / total);
    if (percent == last_percent_ && done != total) return;
    last_percent_ = percent;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta =
        done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    std::fprintf(stderr, "\r%s %3d%% (%zu/%zu) %.1fs, ETA %.1fs\033[K", label_.c_str(), percent, done, total,
                 elapsed, eta);
    shown_ = true;
  }

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace scoretrack::app
