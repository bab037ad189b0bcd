#pragma once
// What the frame loop steps: one tracker per split_by_class entry, chosen by the config's "tracker" key.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::tracking {

using TrackOutput = TrackedBox;

// A detection-tracklet match of the last frame, as CBMOT's training pairs see it (tracker.py tain_data):
// the detection's back-projected centre (float32), class and score, and the tracklet's score before this
// frame's decay and update.
struct MatchRecord {
  float x = 0, y = 0;
  ObjectClass cls = ObjectClass::car;
  double detection_score = 0;
  double track_score = 0;
};

class Tracker {
 public:
  virtual ~Tracker() = default;
  // Start of a scene: all tracklets are forgotten. Ids keep counting so they are unique in a file.
  virtual void reset() = 0;
  // One frame (lag in seconds since the previous frame of the scene); returns the boxes to write, valid
  // until the next call.
  virtual const std::vector<TrackOutput>& step(std::span<const Box> detections, double lag) = 0;
  // The matches of the last step in the reference order (by detection); empty where not recorded.
  virtual std::span<const MatchRecord> last_matches() const { return {}; }
  // How many ids this tracker has given out (its ids are 1 to this, in order): a run split into parts
  // shifts each part's ids by the counts of the parts before it.
  virtual std::uint64_t ids_issued() const = 0;
};

// The point tracker ("tracker": "point", the presets) or the Kalman tracker ("tracker": "kalman").
std::unique_ptr<Tracker> make_tracker(const TrackerConfig& config);

}  // namespace scoretrack::tracking
