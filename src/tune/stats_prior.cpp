#include "scoretrack/tune/stats_prior.hpp"

#include <fmt/format.h>
#include <algorithm>

namespace scoretrack::tune {

tracking::TrackerConfig prior_from_stats(tracking::TrackerConfig c, const DetectorStats& stats) {
  std::size_t detections = 0, zero = 0;
  for (std::size_t i = 0; i < kNumTrackingClasses; ++i) {
    const auto cls = static_cast<ObjectClass>(i);
    const ClassStats& s = stats.classes[i];
    detections += s.detections;
    zero += s.zero_velocity;
    if (!c.output_classes.contains(cls) || s.position.n < kMinMatchesForPrior) continue;
    const std::string name(kClassNames[i]);
    auto& k = c.kalman.classes[i];
    k.noise.position = std::clamp(s.position.sigma(), 0.05, 20.0);
    if (s.velocity.n >= kMinMatchesForPrior) k.noise.velocity = std::clamp(s.velocity.sigma(), 0.05, 50.0);
    if (k.cost == "centre") {
      // The gate is in metres: at least the innovation's 95 % quantile.
      k.gate = std::clamp(std::max(k.gate, kCentreGateSigmas * s.position.sigma()), 0.1, 100.0);
      k.search_radius = std::clamp(std::max(k.search_radius, k.gate + 1.0), 0.5, 60.0);
    } else {
      // Pairs are scored out to where a centre 3 sigma off in each axis still falls.
      k.search_radius =
          std::clamp(std::max(k.search_radius, 3.0 * 1.41421356237 * s.position.sigma()), 0.5, 60.0);
    }
  }
  if (detections > 0 && static_cast<double>(zero) / detections > kMissingVelocityRate)
    c.kalman.use_velocity = false;
  tracking::validate(c);
  return c;
}

}  // namespace scoretrack::tune
