#pragma once
// Streams a nuScenes tracking submission to disk: {"results": {token: [box, ...], ...}, "meta": {...}}.
// Formatting and writing run on a second thread: the producer hands over each sample's boxes and goes on
// tracking while the numbers are printed and the kernel copies them into the page cache. The file
// appears under its final name only after finish().
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/json_writer.hpp"

namespace scoretrack::io {

class TrackingWriter {
 public:
  explicit TrackingWriter(const std::filesystem::path& target, std::size_t max_queued_samples = 64);
  TrackingWriter(const TrackingWriter&) = delete;
  TrackingWriter& operator=(const TrackingWriter&) = delete;
  ~TrackingWriter();  // without finish(): stops and removes the temporary file

  // Queues one sample (copied); blocks while the queue is full; rethrows an error of the writing thread.
  void write_sample(std::string_view token, std::span<const TrackedBox> boxes);
  // Queues samples formatted elsewhere with append_sample (e.g. by several threads), in file order.
  void write_formatted(std::string text);
  // The memory of a written write_formatted text, for the next one (empty if none is spare).
  std::string spare_buffer();
  // One sample as the writer formats it; `first`: the file's first sample (no comma before it).
  static void append_sample(JsonWriter& json, std::string_view token, std::span<const TrackedBox> boxes,
                            bool first);
  // Writes everything queued and the meta block, then renames the file into place.
  void finish(std::string_view meta_json);

 private:
  struct Sample {
    std::string token;
    std::vector<TrackedBox> boxes;
    std::string formatted;  // write_formatted: the bytes to write instead
  };
  void run();
  // Blocks until the queue has room (or rethrows the writer thread's error); returns holding the lock.
  std::unique_lock<std::mutex> wait_for_room();
  // Queues `s` and wakes the writer thread; releases `lock`.
  void enqueue(std::unique_lock<std::mutex>& lock, Sample s);

  AtomicFile file_;
  std::size_t max_queued_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Sample> queue_;
  std::vector<Sample> free_;
  std::vector<std::string> spare_;
  bool done_ = false;
  bool abort_ = false;
  std::string meta_;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace scoretrack::io
