#pragma once
// What the frame loop steps: one tracker per split_by_class entry, chosen by the config's "tracker" key.
#include <memory>
#include <span>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::tracking {

using TrackOutput = TrackedBox;

class Tracker {
 public:
  virtual ~Tracker() = default;
  // Start of a scene: all tracklets are forgotten. Ids keep counting so they are unique in a file.
  virtual void reset() = 0;
  // One frame (lag in seconds since the previous frame of the scene); returns the boxes to write, valid
  // until the next call.
  virtual const std::vector<TrackOutput>& step(std::span<const Box> detections, double lag) = 0;
};

// The point tracker ("tracker": "point", the presets) or the Kalman tracker ("tracker": "kalman").
std::unique_ptr<Tracker> make_tracker(const TrackerConfig& config);

}  // namespace scoretrack::tracking
