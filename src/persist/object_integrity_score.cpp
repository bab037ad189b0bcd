#include "scoretrack/persist/object_integrity_score.hpp"

#include <algorithm>

namespace scoretrack::persist {

double depth_score(double mean_depth, const OisConfig& config) {
  const double s = (mean_depth - config.d_min) / (config.d_max - config.d_min);
  return std::clamp(s, 0.0, 1.0);
}

double object_integrity_score(double s_poc, double mean_depth, const OisConfig& config) {
  return config.poc_weight * s_poc + (1.0 - config.poc_weight) * depth_score(mean_depth, config);
}

}  // namespace scoretrack::persist
