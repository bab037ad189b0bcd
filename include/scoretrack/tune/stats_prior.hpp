#pragma once
// What follows from a detector's measured errors directly, before any search: the Kalman tracker's
// measurement noise is the measured spread, a centre gate covers the innovation's 95 % quantile, and a
// detector whose velocities are often exactly zero (missing) is not trusted for velocity.
#include "scoretrack/tracking/tracker_config.hpp"
#include "scoretrack/tune/detector_stats.hpp"

namespace scoretrack::tune {

inline constexpr std::size_t kMinMatchesForPrior = 30;  // fewer true positives: the class keeps its values
inline constexpr double kMissingVelocityRate = 0.1;     // zero velocities above this: use_velocity false
inline constexpr double kCentreGateSigmas =
    2.45 * 1.41421356237;  // 95 % of a 2-D innovation, two noisy centres

// `base` (a Kalman tracker config) with r_pos, r_vel, centre gates and search radii and use_velocity set
// from `stats`; classes with too few matches keep base's values.
tracking::TrackerConfig prior_from_stats(tracking::TrackerConfig base, const DetectorStats& stats);

}  // namespace scoretrack::tune
