#pragma once
// The frame loop of `scoretrack track`: frames in scene order, detections read per sample from the
// submission file, one tracker (make_tracker) per split_by_class entry, output streamed to a tracking
// submission.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "scoretrack/io/frames.hpp"
#include "scoretrack/io/submission_reader.hpp"
#include "scoretrack/tracking/tracker.hpp"

namespace scoretrack::tracking {

struct TrackRunOptions {
  bool ignore_extra_samples = false;  // detections of samples outside the frame list are otherwise an error
  std::map<std::string, bool> meta_overrides;                         // e.g. {"use_camera": true}
  std::function<void(std::size_t done, std::size_t total)> progress;  // called once per frame
};

struct TrackRunStats {
  std::size_t frames = 0;
  std::size_t scenes = 0;
  std::size_t frames_without_detections = 0;
  std::size_t extra_samples = 0;
  std::uint64_t detections_read = 0;
  std::uint64_t boxes_written = 0;
  std::uint64_t boxes_dropped_over_limit = 0;
  std::size_t samples_over_limit = 0;
  std::uint64_t tracks = 0;  // distinct tracking ids written
};

// Receives each frame's written boxes (e.g. to write a file, or to feed an in-memory evaluation).
using FrameSink = std::function<void(const io::Frame& frame, std::span<const TrackOutput> boxes)>;

// The per-frame loop: resets at scene starts, computes the lag, steps the tracker (one per
// split_by_class entry, their outputs concatenated and their ids kept apart), applies the per-sample box
// limit (highest scores kept) and hands the boxes to the sink. Frames are pushed in order.
class FrameLoop {
 public:
  FrameLoop(const TrackerConfig& config, FrameSink sink);
  void process(const io::Frame& frame, std::span<const Box> detections, bool found);
  const TrackRunStats& stats() const { return stats_; }

 private:
  std::vector<std::unique_ptr<Tracker>> trackers_;
  std::vector<TrackOutput> merged_;
  FrameSink sink_;
  std::size_t limit_;
  double last_timestamp_ = 0;
  TrackRunStats stats_;
  std::vector<TrackOutput> limited_;
  std::vector<std::size_t> order_;
  std::vector<bool> id_written_;
};

// The whole `track` command: reads DETECTIONS, writes OUTPUT atomically.
TrackRunStats track_file(const TrackerConfig& config, const std::filesystem::path& detections,
                         const std::vector<io::Frame>& frames, const std::filesystem::path& output,
                         const TrackRunOptions& options = {});

// The meta block to write: the detections' meta (or CenterPoint's defaults), with overrides applied.
std::string output_meta_json(const std::optional<std::string>& detection_meta,
                             const std::map<std::string, bool>& overrides, const std::string& source);

}  // namespace scoretrack::tracking
