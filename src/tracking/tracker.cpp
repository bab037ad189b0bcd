#include "scoretrack/tracking/tracker.hpp"
#include "scoretrack/tracking/kalman/kalman_tracker.hpp"
#include "scoretrack/tracking/point_tracker.hpp"

namespace scoretrack::tracking {

std::unique_ptr<Tracker> make_tracker(const TrackerConfig& config) {
  if (config.tracker == TrackerKind::kalman) return std::make_unique<kalman::KalmanTracker>(config);
  return std::make_unique<PointTracker>(config);
}

}  // namespace scoretrack::tracking
