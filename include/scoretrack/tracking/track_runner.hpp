#pragma once
// The frame loop of `scoretrack track`: frames in scene order, detections read per sample from the
// submission file, one tracker (make_tracker) per split_by_class entry, output streamed to a tracking
// submission.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scoretrack/io/frames.hpp"
#include "scoretrack/io/submission_reader.hpp"
#include "scoretrack/tracking/tracker.hpp"

namespace scoretrack::tracking {

// Receives each frame's detection-tracklet matches (track --write-training-pairs).
using MatchSink = std::function<void(const io::Frame& frame, std::span<const MatchRecord> matches)>;

struct TrackRunOptions {
  bool ignore_extra_samples = false;  // detections of samples outside the frame list are otherwise an error
  std::map<std::string, bool> meta_overrides;                         // e.g. {"use_camera": true}
  std::function<void(std::size_t done, std::size_t total)> progress;  // called once per frame
  MatchSink on_matches;  // a config with a single tracker only (no per_class entries)
  unsigned threads = 0;  // track_file's worker threads: 0 = one per core, 1 = the frame loop alone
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

// One step of a whole config: a tracker (make_tracker) per split_by_class entry (their outputs
// concatenated, their ids kept apart) and the per-sample box limit (the highest scores kept, in output
// order). The frame loop and the Python binding's incremental Tracker both step through it.
class FrameTracker {
 public:
  explicit FrameTracker(const TrackerConfig& config);
  // Start of a scene: every tracker forgets its tracklets (ids keep counting).
  void reset();
  // The boxes to write for this frame; valid until the next call.
  std::span<const TrackOutput> step(std::span<const Box> detections, double lag);
  // The last step's matches of the single tracker (empty with per_class trackers).
  std::span<const MatchRecord> last_matches() const;
  std::uint64_t boxes_dropped_over_limit() const { return boxes_dropped_; }
  std::size_t samples_over_limit() const { return samples_over_limit_; }
  // The ids each tracker has issued so far (Tracker::ids_issued), in tracker order.
  std::vector<std::uint64_t> ids_issued() const;

 private:
  std::vector<std::unique_ptr<Tracker>> trackers_;
  std::vector<TrackOutput> merged_;
  std::size_t limit_;
  std::vector<TrackOutput> limited_;
  std::vector<std::size_t> order_;
  std::uint64_t boxes_dropped_ = 0;
  std::size_t samples_over_limit_ = 0;
};

// The ids a FrameTracker of offsets.size() trackers wrote, as a FrameTracker that had issued `offsets`
// ids per tracker before writes them: how a scene tracked on its own gets the ids of one run through all.
void shift_ids(std::span<TrackOutput> boxes, std::span<const std::uint64_t> offsets);

// The per-frame loop: resets at scene starts, computes the lag, steps the FrameTracker and hands the
// boxes to the sink. Frames are pushed in order.
class FrameLoop {
 public:
  FrameLoop(const TrackerConfig& config, FrameSink sink, MatchSink matches = {});
  void process(const io::Frame& frame, std::span<const Box> detections, bool found);
  TrackRunStats stats() const;
  const FrameTracker& tracker() const { return tracker_; }

 private:
  FrameTracker tracker_;
  FrameSink sink_;
  MatchSink matches_;
  double last_timestamp_ = 0;
  TrackRunStats stats_;
  std::vector<bool> id_written_;
};

// Reading a detection file in frame order on the calling thread while `consume` runs on a second one
// (bounded queue, recycled buffers). A frame whose sample is absent is consumed with found = false;
// samples outside the frame list are an error unless ignore_extra_samples.
struct FrameReadOptions {
  bool ignore_extra_samples = false;
  std::function<void(std::size_t done, std::size_t total)> progress;
  io::SubmissionReaderOptions reader;
};
struct FrameReadResult {
  std::size_t extra_samples = 0;
  std::optional<std::string> meta_json;
};
using FrameConsumer = std::function<void(std::size_t frame_index, std::span<const Box> boxes, bool found)>;
FrameReadResult read_frames_in_order(const std::filesystem::path& detections,
                                     const std::vector<io::Frame>& frames, const FrameReadOptions& options,
                                     const FrameConsumer& consume);

// The same reading on the calling thread alone, unparsed: `consume` gets each frame's sample (null when
// absent) and its raw text (followed by io::SampleParser::padding() readable bytes; valid during the call),
// in frame order, for a SampleParser to parse anywhere.
struct FrameScanOptions {
  bool ignore_extra_samples = false;
  io::SubmissionReaderOptions reader;
};
using FrameTextConsumer =
    std::function<void(std::size_t frame_index, const io::SampleSlice* sample, std::string_view text)>;
FrameReadResult scan_frames_in_order(const std::filesystem::path& detections,
                                     const std::vector<io::Frame>& frames, const FrameScanOptions& options,
                                     const FrameTextConsumer& consume);

// The same with the output going to `sink`; `meta_json` receives the output meta block (output_meta_json).
TrackRunStats track_detections(const TrackerConfig& config, const std::filesystem::path& detections,
                               const std::vector<io::Frame>& frames, const FrameSink& sink,
                               const TrackRunOptions& options, std::string& meta_json);

// Detections already in memory, per sample in submission order (each box checked as the reader checks
// a file's boxes: io::check_detection_box); `source` names them in messages.
struct DetectionSamples {
  std::vector<std::pair<std::string, std::vector<Box>>> samples;
  std::optional<std::string> meta_json;  // the raw JSON text of "meta", if any
};

// track_detections over in-memory detections: the same frame loop, checks and stats.
TrackRunStats track_detection_samples(const TrackerConfig& config, const DetectionSamples& detections,
                                      const std::string& source, const std::vector<io::Frame>& frames,
                                      const FrameSink& sink, const TrackRunOptions& options,
                                      std::string& meta_json);

// The warnings of a finished run: frames without detections, skipped samples, boxes over the limit.
void report_track_stats(const TrackRunStats& stats, const TrackerConfig& config, const std::string& source);

// A meta flag that may be overridden (use_camera, use_lidar, use_radar, use_map, use_external); ConfigError
// starting with `prefix` otherwise.
void check_meta_key(const std::string& key, const std::string& prefix);

// The meta block to write: the detections' meta (or CenterPoint's defaults), with overrides applied.
std::string output_meta_json(const std::optional<std::string>& detection_meta,
                             const std::map<std::string, bool>& overrides, const std::string& source);

}  // namespace scoretrack::tracking
