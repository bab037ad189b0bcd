#include "scoretrack/tracking/kalman/score_lifecycle.hpp"

#include <algorithm>

namespace scoretrack::tracking::kalman {

LifeState born(const TrackerConfig& c, double detection_score, bool without_tracklets) {
  LifeState s;
  s.score = detection_score;
  s.age = 1;
  s.active = without_tracklets
                 ? c.min_hits
                 : ((!c.detection_threshold || detection_score > *c.detection_threshold) ? 1 : 0);
  return s;
}

LifeState matched(const TrackerConfig& c, const LifeState& old, double detection_score) {
  LifeState s;
  s.score = c.lifecycle == Lifecycle::score
                ? refine_score(c, detection_score, std::clamp(old.score - c.decay, 0.0, 1.0))
                : detection_score;
  s.age = 1;
  s.active = old.active + 1;
  return s;
}

std::optional<LifeState> missed(const TrackerConfig& c, const LifeState& old) {
  LifeState s = old;
  if (c.lifecycle == Lifecycle::score) s.score -= c.decay;
  if (old.age >= c.max_age || (c.deletion_threshold && !(s.score > *c.deletion_threshold)))
    return std::nullopt;
  s.age = old.age + 1;
  s.active = (c.activation_threshold && s.score > *c.activation_threshold) ? old.active + 1 : 0;
  return s;
}

}  // namespace scoretrack::tracking::kalman
