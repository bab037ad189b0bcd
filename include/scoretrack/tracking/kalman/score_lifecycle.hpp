#pragma once
// The tracklet lifecycle of CBMOT (Benbarka et al. 2021) as pure functions of the shared TrackerConfig
// (lifecycle, score_update, decay, max_age, min_hits and the three thresholds): what the Kalman tracker
// uses to decide which tracklets live and which are written. Same rules as the point tracker's.
#include <optional>

#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::tracking::kalman {

struct LifeState {
  double score = 0;  // the refined score (count lifecycle: the last detection's score)
  int age = 1;       // 1 when matched this frame, +1 per missed frame
  int active = 0;    // consecutive matched (or activated coasting) frames
};

// A new tracklet. Born while there were no tracklets at all (a scene's first frame): active = min_hits
// at once (CBMOT's rule); otherwise active iff its score is above the detection threshold.
LifeState born(const TrackerConfig& c, double detection_score, bool without_tracklets);
// Matched: the tracklet's score minus the decay, clipped to [0, 1], fused with the detection's score.
LifeState matched(const TrackerConfig& c, const LifeState& old, double detection_score);
// Missed: the decay subtracted (not clipped); nullopt when the tracklet dies (age limit or score not above
// the deletion threshold). It stays active (written) while its score is above the activation threshold.
std::optional<LifeState> missed(const TrackerConfig& c, const LifeState& old);
inline bool written(const TrackerConfig& c, const LifeState& s) {
  return s.active >= c.min_hits;
}

}  // namespace scoretrack::tracking::kalman
