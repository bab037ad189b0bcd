#include "scoretrack/io/background_writer.hpp"

namespace scoretrack::io {

BackgroundWriter::BackgroundWriter(const std::filesystem::path& target, std::size_t max_queued_blocks)
    : file_(target), max_queued_(max_queued_blocks == 0 ? 1 : max_queued_blocks), thread_([this] { run(); }) {}

BackgroundWriter::~BackgroundWriter() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void BackgroundWriter::submit(std::string& block) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < max_queued_ || error_; });
  if (error_) std::rethrow_exception(error_);
  std::string spare;
  if (!free_.empty()) {
    spare = std::move(free_.back());
    free_.pop_back();
  }
  spare.swap(block);  // `block` gets the recycled buffer, the queue gets the bytes
  block.clear();
  queue_.push_back(std::move(spare));
  lock.unlock();
  changed_.notify_all();
}

void BackgroundWriter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stop requested and nothing left
    std::string block = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    changed_.notify_all();
    try {
      file_.write(block);
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
    block.clear();
    lock.lock();
    free_.push_back(std::move(block));
  }
}

void BackgroundWriter::finish() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
  if (error_) std::rethrow_exception(error_);
  file_.commit();
}

}  // namespace scoretrack::io
