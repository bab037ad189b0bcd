#include "scoretrack/io/tracking_writer.hpp"

#include <charconv>

#include "scoretrack/core/threads.hpp"
#include "scoretrack/io/json_writer.hpp"

namespace scoretrack::io {
namespace {

void format_box(JsonWriter& json, std::string_view token, const TrackedBox& t) {
  const Box& b = t.box;
  char id[24];
  const auto r = std::to_chars(id, id + sizeof id, t.id);
  // CBMOT's field order; compact separators (a tenth fewer bytes to print and copy than json.dump's).
  json.raw("{\"sample_token\":").string(token);
  json.raw(",\"translation\":[")
      .number(b.translation[0])
      .raw(',')
      .number(b.translation[1])
      .raw(',')
      .number(b.translation[2]);
  json.raw("],\"size\":[").number(b.size[0]).raw(',').number(b.size[1]).raw(',').number(b.size[2]);
  json.raw("],\"rotation\":[")
      .number(b.rotation[0])
      .raw(',')
      .number(b.rotation[1])
      .raw(',')
      .number(b.rotation[2])
      .raw(',')
      .number(b.rotation[3]);
  json.raw("],\"velocity\":[").number(b.velocity[0]).raw(',').number(b.velocity[1]);
  json.raw("],\"tracking_id\":\"").raw(std::string_view(id, static_cast<std::size_t>(r.ptr - id)));
  json.raw("\",\"tracking_name\":\"").raw(class_name(b.name)).raw("\",\"tracking_score\":").number(b.score);
  json.raw('}');
}

}  // namespace

TrackingWriter::TrackingWriter(const std::filesystem::path& target, std::size_t max_queued_samples)
    : file_(target),
      max_queued_(max_queued_samples == 0 ? 1 : max_queued_samples),
      thread_(start_thread("writing " + target.string(), [this] { run(); })) {}

TrackingWriter::~TrackingWriter() {
  {
    std::lock_guard lock(mutex_);
    abort_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::unique_lock<std::mutex> TrackingWriter::wait_for_room() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < max_queued_ || error_; });
  if (error_) std::rethrow_exception(error_);
  return lock;
}

void TrackingWriter::enqueue(std::unique_lock<std::mutex>& lock, Sample s) {
  if (!lock.owns_lock()) lock.lock();
  queue_.push_back(std::move(s));
  lock.unlock();
  changed_.notify_all();
}

void TrackingWriter::write_sample(std::string_view token, std::span<const TrackedBox> boxes) {
  auto lock = wait_for_room();
  Sample s;
  if (!free_.empty()) {
    s = std::move(free_.back());
    free_.pop_back();
  }
  lock.unlock();  // the copies below need no lock
  s.token.assign(token);
  s.boxes.assign(boxes.begin(), boxes.end());
  s.formatted.clear();
  enqueue(lock, std::move(s));
}

void TrackingWriter::write_formatted(std::string text) {
  auto lock = wait_for_room();
  Sample s;
  s.formatted = std::move(text);
  enqueue(lock, std::move(s));
}

std::string TrackingWriter::spare_buffer() {
  std::lock_guard lock(mutex_);
  if (spare_.empty()) return {};
  std::string s = std::move(spare_.back());
  spare_.pop_back();
  return s;
}

void TrackingWriter::append_sample(JsonWriter& json, std::string_view token,
                                   std::span<const TrackedBox> boxes, bool first) {
  if (!first) json.raw(',');
  json.string(token).raw(":[");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (i) json.raw(',');
    format_box(json, token, boxes[i]);
  }
  json.raw(']');
}

void TrackingWriter::run() {
  try {
    JsonWriter json([this](std::string_view bytes) { file_.write(bytes); });
    json.raw("{\"results\":{");
    bool first_sample = true;
    std::unique_lock lock(mutex_);
    for (;;) {
      changed_.wait(lock, [&] { return abort_ || done_ || !queue_.empty(); });
      if (abort_) return;
      if (queue_.empty()) break;  // done and drained
      Sample s = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      changed_.notify_all();
      if (!s.formatted.empty()) {
        json.flush();
        file_.write(s.formatted);
        lock.lock();
        if (spare_.size() < max_queued_ + 4) spare_.push_back(std::move(s.formatted));
      } else {
        append_sample(json, s.token, s.boxes, first_sample);
        lock.lock();
        free_.push_back(std::move(s));
      }
      first_sample = false;
    }
    // "meta" goes last, as CenterPoint writes it: it is only known once the whole input was scanned.
    json.raw("},\"meta\":").raw(meta_).raw("}\n");
    json.flush();
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    changed_.notify_all();
  }
}

void TrackingWriter::finish(std::string_view meta_json) {
  {
    std::lock_guard lock(mutex_);
    meta_ = meta_json;
    done_ = true;
  }
  changed_.notify_all();
  thread_.join();
  if (error_) std::rethrow_exception(error_);
  file_.commit();
}

}  // namespace scoretrack::io
