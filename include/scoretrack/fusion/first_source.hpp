#pragma once
// The fusion stage's first source when a tracker runs in the same pass (`track --fuse`, `sweep --fuse`):
// what the tracker hands the fusion each frame. CBMOT's point tracker hands its whole tracklet list
// (main.py 227); any other tracker hands the boxes it writes, exactly as `fuse --tracks` reads them back
// from its output file, so that `track --fuse` equals `track` followed by `fuse`.
#include <memory>
#include <span>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/fusion/fusion_frame.hpp"
#include "scoretrack/fusion/second_source_file.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/tracking/point_tracker.hpp"
#include "scoretrack/tracking/track_runner.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::fusion {

struct FirstSourceFrame {
  std::vector<FirstTracklet> tracklets;
  std::span<const Box> speed_boxes;  // whose speeds enter the scene's medians; valid until the next step
};

class FirstSource {
 public:
  virtual ~FirstSource() = default;
  // Resets at scene starts, steps the tracker on the frame's detections.
  virtual FirstSourceFrame step(const io::Frame& frame, std::span<const Box> detections) = 0;
};

// The point tracker's tracklet list: every tracklet in the tracker's list order (trackers of a per_class
// config one after the other, ids as FrameLoop spaces them); the medians come from the detections.
class TrackletSource final : public FirstSource {
 public:
  explicit TrackletSource(const tracking::TrackerConfig& config);
  FirstSourceFrame step(const io::Frame& frame, std::span<const Box> detections) override;

 private:
  std::vector<tracking::PointTracker> trackers_;
  double last_timestamp_ = 0;
};

// The written boxes of any config (FrameTracker: per-class trackers, the per-sample box limit) as a
// tracking submission carries them: no attribute, ids renumbered per scene as fuse_files does; the
// medians come from these boxes.
class WrittenBoxSource final : public FirstSource {
 public:
  explicit WrittenBoxSource(const tracking::TrackerConfig& config);
  FirstSourceFrame step(const io::Frame& frame, std::span<const Box> detections) override;

 private:
  tracking::FrameTracker tracker_;
  ClassSet output_classes_;
  SceneIdMap ids_;
  std::vector<Box> boxes_;
  double last_timestamp_ = 0;
};

// TrackletSource when every tracker of the config is the point tracker, else WrittenBoxSource.
std::unique_ptr<FirstSource> make_first_source(const tracking::TrackerConfig& config);

}  // namespace scoretrack::fusion
