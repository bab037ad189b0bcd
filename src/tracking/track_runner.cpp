#include "scoretrack/tracking/track_runner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <exception>
#include <nlohmann/json.hpp>
#include <numeric>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include "scoretrack/core/bounded_queue.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/core/threads.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::tracking {
namespace {

// Tracker k's id among n trackers' merged output: spaced so that different trackers' ids never collide.
std::uint64_t spaced_id(std::uint64_t id, std::uint64_t k, std::uint64_t n) {
  return id * n + k;
}

}  // namespace

FrameTracker::FrameTracker(const TrackerConfig& config)
    : limit_(static_cast<std::size_t>(config.max_boxes_per_sample)) {
  for (const auto& c : split_by_class(config)) trackers_.push_back(make_tracker(c));
}

void FrameTracker::reset() {
  for (auto& t : trackers_) t->reset();
}

std::span<const TrackOutput> FrameTracker::step(std::span<const Box> dets, double lag) {
  throw_if_interrupted();  // every frame of every tracker (track, sweep) passes here
  // Every tracker sees the whole frame (an empty frame ends all tracklets, as in the references).
  const std::vector<TrackOutput>* stepped = &merged_;
  if (trackers_.size() == 1) {
    stepped = &trackers_.front()->step(dets, lag);
  } else {
    merged_.clear();
    const std::uint64_t n = trackers_.size();
    for (std::uint64_t k = 0; k < n; ++k) {
      for (TrackOutput o : trackers_[k]->step(dets, lag)) {
        o.id = spaced_id(o.id, k, n);
        merged_.push_back(o);
      }
    }
  }
  const auto& out = *stepped;
  if (out.size() <= limit_) return out;
  // Keep the highest scores, in their original order (stable on ties).
  order_.resize(out.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return out[a].box.score > out[b].box.score; });
  order_.resize(limit_);
  std::sort(order_.begin(), order_.end());
  limited_.clear();
  for (std::size_t i : order_) limited_.push_back(out[i]);
  boxes_dropped_ += out.size() - limit_;
  ++samples_over_limit_;
  return limited_;
}

std::span<const MatchRecord> FrameTracker::last_matches() const {
  if (trackers_.size() != 1) return {};
  return trackers_.front()->last_matches();
}

std::vector<std::uint64_t> FrameTracker::ids_issued() const {
  std::vector<std::uint64_t> ids;
  for (const auto& t : trackers_) ids.push_back(t->ids_issued());
  return ids;
}

void shift_ids(std::span<TrackOutput> boxes, std::span<const std::uint64_t> offsets) {
  const std::uint64_t n = offsets.size();
  if (n == 1) {
    for (auto& b : boxes) b.id += offsets[0];
    return;
  }
  for (auto& b : boxes) b.id = spaced_id(b.id / n + offsets[b.id % n], b.id % n, n);
}

FrameLoop::FrameLoop(const TrackerConfig& config, FrameSink sink, MatchSink matches)
    : tracker_(config), sink_(std::move(sink)), matches_(std::move(matches)) {}

void FrameLoop::process(const io::Frame& frame, std::span<const Box> dets, bool found) {
  if (frame.first) {
    tracker_.reset();
    last_timestamp_ = frame.timestamp;
    ++stats_.scenes;
  }
  const double lag = frame.timestamp - last_timestamp_;
  last_timestamp_ = frame.timestamp;
  if (!found) ++stats_.frames_without_detections;
  stats_.detections_read += dets.size();
  const std::span<const TrackOutput> written = tracker_.step(dets, lag);
  if (matches_) matches_(frame, tracker_.last_matches());
  for (const auto& b : written) {
    if (b.id >= id_written_.size())
      id_written_.resize(std::max<std::size_t>(2 * id_written_.size(), b.id + 1));
    if (!id_written_[b.id]) {
      id_written_[b.id] = true;
      ++stats_.tracks;
    }
  }
  stats_.boxes_written += written.size();
  sink_(frame, written);
  ++stats_.frames;
}

TrackRunStats FrameLoop::stats() const {
  TrackRunStats s = stats_;
  s.boxes_dropped_over_limit = tracker_.boxes_dropped_over_limit();
  s.samples_over_limit = tracker_.samples_over_limit();
  return s;
}

void report_track_stats(const TrackRunStats& stats, const TrackerConfig& config, const std::string& source) {
  if (stats.frames_without_detections) {
    spdlog::warn("{} of {} frames have no detections in {}; tracked as empty frames",
                 stats.frames_without_detections, stats.frames, source);
  }
  if (stats.extra_samples)
    spdlog::warn("{} samples of {} are not in the frame list and were skipped", stats.extra_samples, source);
  if (stats.boxes_dropped_over_limit) {
    spdlog::warn("{} boxes dropped in {} samples over the limit of {} boxes per sample",
                 stats.boxes_dropped_over_limit, stats.samples_over_limit, config.max_boxes_per_sample);
  }
}

void check_meta_key(const std::string& key, const std::string& prefix) {
  static constexpr std::string_view kMetaKeys[] = {"use_camera", "use_lidar", "use_radar", "use_map",
                                                   "use_external"};
  if (std::find(std::begin(kMetaKeys), std::end(kMetaKeys), key) == std::end(kMetaKeys)) {
    throw ConfigError(prefix + excerpt(key) +
                      ": not a nuScenes meta key (use_camera, use_lidar, use_radar, use_map, use_external)");
  }
}

std::string output_meta_json(const std::optional<std::string>& detection_meta,
                             const std::map<std::string, bool>& overrides, const std::string& source) {
  nlohmann::json meta = {{"use_camera", false},
                         {"use_lidar", true},
                         {"use_radar", false},
                         {"use_map", false},
                         {"use_external", false}};
  if (detection_meta) {
    try {
      meta = io::parse_json(*detection_meta, source + ": \"meta\"", io::JsonKind::input);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(source, "\"meta\"", "malformed JSON");
    } catch (const nlohmann::json::exception&) {  // out_of_range: a number beyond double's range
      throw InputError(source, "\"meta\"", "a number is out of range");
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

namespace {

struct ParsedFrame {
  std::size_t index = 0;
  bool found = false;
  std::vector<Box> boxes;
};

// Thrown into the reader's scan when the tracking thread has failed, to stop reading.
struct TrackingStopped {};

}  // namespace

TrackRunStats track_detections(const TrackerConfig& config, const std::filesystem::path& detections,
                               const std::vector<io::Frame>& frames, const FrameSink& sink,
                               const TrackRunOptions& options, std::string& meta_json) {
  // The frame loop runs on the consumer thread of the read; the writer has a third.
  FrameLoop loop(config, sink, options.on_matches);
  const FrameReadResult read = read_frames_in_order(
      detections, frames,
      FrameReadOptions{.ignore_extra_samples = options.ignore_extra_samples,
                       .progress = options.progress,
                       .reader = io::SubmissionReaderOptions{.kind = io::SubmissionKind::detection}},
      [&](std::size_t index, std::span<const Box> boxes, bool found) {
        loop.process(frames[index], boxes, found);
      });
  TrackRunStats stats = loop.stats();
  stats.extra_samples = read.extra_samples;
  meta_json = output_meta_json(read.meta_json, options.meta_overrides, detections.string());
  return stats;
}

TrackRunStats track_detection_samples(const TrackerConfig& config, const DetectionSamples& detections,
                                      const std::string& source, const std::vector<io::Frame>& frames,
                                      const FrameSink& sink, const TrackRunOptions& options,
                                      std::string& meta_json) {
  std::unordered_set<std::string_view> frame_tokens;
  frame_tokens.reserve(frames.size());
  for (const auto& f : frames) frame_tokens.insert(f.token);
  std::unordered_map<std::string_view, std::size_t> index;
  index.reserve(detections.samples.size());
  std::size_t extra = 0;
  for (std::size_t i = 0; i < detections.samples.size(); ++i) {
    const std::string& token = detections.samples[i].first;
    if (!frame_tokens.count(token)) {
      if (!options.ignore_extra_samples) {
        throw InputError(source, sample_place(token),
                         "not in the frame list (use --ignore-extra-samples to skip such samples)");
      }
      ++extra;
    }
    if (!index.emplace(token, i).second)
      throw InputError(source, sample_place(token), "duplicate sample token");
  }
  meta_json = output_meta_json(detections.meta_json, options.meta_overrides, source);
  FrameLoop loop(config, sink, options.on_matches);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto it = index.find(frames[f].token);
    if (it == index.end())
      loop.process(frames[f], {}, false);
    else
      loop.process(frames[f], detections.samples[it->second].second, true);
    if (options.progress) options.progress(f + 1, frames.size());
  }
  TrackRunStats stats = loop.stats();
  stats.extra_samples = extra;
  return stats;
}

FrameReadResult scan_frames_in_order(const std::filesystem::path& detections,
                                     const std::vector<io::Frame>& frames, const FrameScanOptions& options,
                                     const FrameTextConsumer& consume) {
  std::unordered_set<std::string_view> frame_tokens;
  frame_tokens.reserve(frames.size());
  for (const auto& f : frames) frame_tokens.insert(f.token);

  std::size_t next = 0;
  // Samples that come in frame order are consumed during the scan itself (one read of the file); the
  // rest are read back by offset afterwards.
  io::ScanVisitor visitor;
  visitor.parse_now = [&](std::string_view token) {
    if (!frame_tokens.count(token) && !options.ignore_extra_samples) {
      throw InputError(detections.string(), sample_place(token),
                       "not in the frame list (use --ignore-extra-samples to skip such samples)");
    }
    return next < frames.size() && frames[next].token == token;
  };
  visitor.on_text = [&](const io::SampleSlice& slice, std::string_view text) {
    consume(next++, &slice, text);
  };

  io::SubmissionReader reader(detections, options.reader, visitor);
  std::size_t extra = 0;
  for (const auto& s : reader.samples()) extra += frame_tokens.count(s.token) ? 0 : 1;
  for (; next < frames.size();) {
    const auto* slice = reader.find(frames[next].token);
    consume(next++, slice, slice ? reader.read_text(*slice) : std::string_view{});
  }
  return FrameReadResult{.extra_samples = extra, .meta_json = reader.meta_json()};
}

FrameReadResult read_frames_in_order(const std::filesystem::path& detections,
                                     const std::vector<io::Frame>& frames, const FrameReadOptions& options,
                                     const FrameConsumer& consume) {
  // Two stages on their own threads: this one reads and parses, `consumer` runs the frame loop. Bounded
  // queues keep memory flat; frame buffers are recycled.
  BoundedQueue<ParsedFrame> parsed_frames(32);
  BoundedQueue<std::vector<Box>> free_buffers(40);
  std::exception_ptr consumer_error;
  std::thread consumer = start_thread("the tracking stage", [&] {
    try {
      while (auto f = parsed_frames.pop()) {
        consume(f->index, f->boxes, f->found);
        free_buffers.push(std::move(f->boxes));
      }
    } catch (...) {
      consumer_error = std::current_exception();
      parsed_frames.abort();
      free_buffers.abort();
    }
  });
  struct JoinOnExit {  // if reading fails, stop the consumer thread before the error propagates
    BoundedQueue<ParsedFrame>& queue;
    std::thread& thread;
    ~JoinOnExit() {
      if (thread.joinable()) {
        queue.abort();
        thread.join();
      }
    }
  } join_on_exit{parsed_frames, consumer};

  io::SampleParser parser(detections.string(), options.reader);
  FrameReadResult read;
  try {
    read = scan_frames_in_order(
        detections, frames, {.ignore_extra_samples = options.ignore_extra_samples, .reader = options.reader},
        [&](std::size_t index, const io::SampleSlice* slice, std::string_view text) {
          std::vector<Box> boxes = free_buffers.try_pop().value_or(std::vector<Box>{});
          boxes.clear();
          if (slice) {
            const auto parsed = parser.parse(text.data(), text.size(), *slice);
            boxes.assign(parsed.begin(), parsed.end());
          }
          if (!parsed_frames.push({index, slice != nullptr, std::move(boxes)})) throw TrackingStopped{};
          if (options.progress) options.progress(index + 1, frames.size());
        });
  } catch (const TrackingStopped&) {
    // consumer_error is rethrown below
  }
  parsed_frames.close();
  consumer.join();
  if (consumer_error) std::rethrow_exception(consumer_error);
  return read;
}

}  // namespace scoretrack::tracking
