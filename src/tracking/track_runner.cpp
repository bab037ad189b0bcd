#include "scoretrack/tracking/track_runner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <nlohmann/json.hpp>
#include <numeric>
#include <unordered_set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/tracking_writer.hpp"

namespace scoretrack::tracking {

TrackRunStats run_tracker(const TrackerConfig& config, const std::vector<io::Frame>& frames,
                          const std::function<std::span<const Box>(const io::Frame&, bool& found)>& detections_for,
                          const FrameSink& sink, const std::function<void(std::size_t, std::size_t)>& progress) {
  TrackRunStats stats;
  PointTracker tracker(config);
  double last_timestamp = 0;
  std::vector<TrackOutput> limited;
  std::vector<std::size_t> order;
  std::vector<bool> id_written;
  const auto limit = static_cast<std::size_t>(config.max_boxes_per_sample);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const io::Frame& frame = frames[f];
    if (frame.first) {
      tracker.reset();
      last_timestamp = frame.timestamp;
      ++stats.scenes;
    }
    const double lag = frame.timestamp - last_timestamp;
    last_timestamp = frame.timestamp;
    bool found = true;
    const auto dets = detections_for(frame, found);
    if (!found) ++stats.frames_without_detections;
    stats.detections_read += dets.size();
    const auto& out = tracker.step(dets, lag);
    std::span<const TrackOutput> written(out);
    if (out.size() > limit) {
      // Keep the highest scores, in their original order (stable on ties).
      order.resize(out.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return out[a].box.score > out[b].box.score; });
      order.resize(limit);
      std::sort(order.begin(), order.end());
      limited.clear();
      for (std::size_t i : order) limited.push_back(out[i]);
      stats.boxes_dropped_over_limit += out.size() - limit;
      ++stats.samples_over_limit;
      written = limited;
    }
    for (const auto& b : written) {
      if (b.id >= id_written.size()) id_written.resize(std::max<std::size_t>(2 * id_written.size(), b.id + 1));
      if (!id_written[b.id]) {
        id_written[b.id] = true;
        ++stats.tracks;
      }
    }
    stats.boxes_written += written.size();
    sink(frame, written);
    ++stats.frames;
    if (progress) progress(f + 1, frames.size());
  }
  return stats;
}

std::string output_meta_json(const std::optional<std::string>& detection_meta,
                             const std::map<std::string, bool>& overrides, const std::string& source) {
  nlohmann::json meta = {{"use_camera", false}, {"use_lidar", true}, {"use_radar", false},
                         {"use_map", false},    {"use_external", false}};
  if (detection_meta) {
    try {
      meta = nlohmann::json::parse(*detection_meta);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(source, "\"meta\"", "malformed JSON");
    }
    if (!meta.is_object()) throw InputError(source, "\"meta\"", "must be an object");
  }
  for (const auto& [key, value] : overrides) meta[key] = value;
  // Same separators as Python's json.dump.
  std::string text = "{";
  bool first = true;
  for (const auto& [key, value] : meta.items()) {
    if (!first) text += ", ";
    first = false;
    text += nlohmann::json(key).dump() + ": " + value.dump();
  }
  return text + "}";
}

TrackRunStats track_file(const TrackerConfig& config, const std::filesystem::path& detections,
                         const std::vector<io::Frame>& frames, const std::filesystem::path& output,
                         const TrackRunOptions& options) {
  io::SubmissionReader reader(detections, {.kind = io::SubmissionKind::detection});
  spdlog::debug("{}: {} samples indexed", detections.string(), reader.samples().size());

  std::unordered_set<std::string_view> frame_tokens;
  frame_tokens.reserve(frames.size());
  for (const auto& f : frames) frame_tokens.insert(f.token);
  std::size_t extra = 0;
  for (const auto& s : reader.samples()) {
    if (frame_tokens.count(s.token)) continue;
    if (!options.ignore_extra_samples) {
      throw InputError(detections.string(), "sample " + s.token,
                       "not in the frame list (use --ignore-extra-samples to skip such samples)");
    }
    ++extra;
  }

  const std::string meta = output_meta_json(reader.meta_json(), options.meta_overrides, detections.string());
  io::TrackingWriter writer(output, meta);
  std::vector<Box> boxes;
  char id_text[24];
  auto detections_for = [&](const io::Frame& frame, bool& found) -> std::span<const Box> {
    boxes.clear();
    const auto* slice = reader.find(frame.token);
    found = slice != nullptr;
    if (slice) {
      for (const auto& b : reader.read(*slice)) boxes.push_back(b);
    }
    return boxes;
  };
  auto sink = [&](const io::Frame& frame, std::span<const TrackOutput> written) {
    writer.begin_sample(frame.token);
    for (const auto& t : written) {
      const auto r = std::to_chars(id_text, id_text + sizeof id_text, t.id);
      writer.box(t.box, std::string_view(id_text, static_cast<std::size_t>(r.ptr - id_text)));
    }
    writer.end_sample();
  };
  TrackRunStats stats = run_tracker(config, frames, detections_for, sink, options.progress);
  stats.extra_samples = extra;
  writer.finish();
  return stats;
}

}  // namespace scoretrack::tracking
