#pragma once
// Writes blocks to an AtomicFile on a second thread, so that the kernel's copy into the page cache
// (the largest single cost of writing a gigabyte of JSON here) overlaps with the producer's work.
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scoretrack/io/atomic_file.hpp"

namespace scoretrack::io {

class BackgroundWriter {
 public:
  explicit BackgroundWriter(const std::filesystem::path& target, std::size_t max_queued_blocks = 8);
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;
  ~BackgroundWriter();  // without finish(): stops the thread and removes the temporary file

  // Takes the bytes of `block` (leaving it empty with its capacity); blocks while the queue is full.
  // Rethrows an error of the writing thread.
  void submit(std::string& block);
  // Writes what is queued, then renames the file into place.
  void finish();

 private:
  void run();

  AtomicFile file_;
  std::size_t max_queued_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::string> queue_;
  std::vector<std::string> free_;
  bool stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace scoretrack::io
