#include "scoretrack/fusion/first_source.hpp"

#include <algorithm>
#include <string>

namespace scoretrack::fusion {

TrackletSource::TrackletSource(const tracking::TrackerConfig& config) {
  for (auto& c : tracking::split_by_class(config)) trackers_.emplace_back(std::move(c));
}

FirstSourceFrame TrackletSource::step(const io::Frame& frame, std::span<const Box> detections) {
  if (frame.first) {
    for (auto& t : trackers_) t.reset();
    last_timestamp_ = frame.timestamp;
  }
  const double lag = frame.timestamp - last_timestamp_;
  last_timestamp_ = frame.timestamp;
  FirstSourceFrame out;
  out.speed_boxes = detections;
  const std::uint64_t n = trackers_.size();
  for (std::uint64_t k = 0; k < n; ++k) {
    auto& tracker = trackers_[k];
    tracker.step(detections, lag);
    const auto& cfg = tracker.config();
    // main.py 227: the fusion gets the tracker's whole list `ret` (matched, newborn, coasting).
    for (const tracking::Tracklet& t : tracker.tracklets()) {
      FirstTracklet f;
      f.box = t.box;
      f.ct = t.ct;
      f.id = static_cast<std::int64_t>(n == 1 ? t.id : t.id * n + k);
      f.writable = t.active >= cfg.min_hits && cfg.output_classes.contains(t.box.name);
      out.tracklets.push_back(f);
    }
  }
  return out;
}

WrittenBoxSource::WrittenBoxSource(const tracking::TrackerConfig& config)
    : tracker_(config), output_classes_(config.output_classes) {}

FirstSourceFrame WrittenBoxSource::step(const io::Frame& frame, std::span<const Box> detections) {
  if (frame.first) {
    tracker_.reset();
    ids_.reset();
    last_timestamp_ = frame.timestamp;
  }
  const double lag = frame.timestamp - last_timestamp_;
  last_timestamp_ = frame.timestamp;
  FirstSourceFrame out;
  boxes_.clear();
  for (const tracking::TrackOutput& o : tracker_.step(detections, lag)) {
    // The fields a tracking submission carries (io/tracking_writer.cpp), nothing else.
    Box b;
    b.translation = o.box.translation;
    b.size = o.box.size;
    b.rotation = o.box.rotation;
    b.velocity = o.box.velocity;
    b.name = o.box.name;
    b.score = o.box.score;
    FirstTracklet t;
    t.box = b;
    t.ct = {b.translation[0], b.translation[1]};
    t.id = ids_.id(std::to_string(o.id));  // the file's "tracking_id" is a string
    t.writable = output_classes_.contains(b.name);
    out.tracklets.push_back(t);
    boxes_.push_back(b);
  }
  out.speed_boxes = boxes_;
  return out;
}

std::unique_ptr<FirstSource> make_first_source(const tracking::TrackerConfig& config) {
  const auto trackers = tracking::split_by_class(config);
  const bool point = std::all_of(trackers.begin(), trackers.end(), [](const tracking::TrackerConfig& c) {
    return c.tracker == tracking::TrackerKind::point;
  });
  if (point) return std::make_unique<TrackletSource>(config);
  return std::make_unique<WrittenBoxSource>(config);
}

}  // namespace scoretrack::fusion
