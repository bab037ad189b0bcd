#pragma once
// The Object Integrity Score of Choi et al. 2019: a detection's trustworthiness from its class
// probability and how far away it was seen (close-range views are where the detector's label drifts).
#include "scoretrack/persist/ois_config.hpp"

namespace scoretrack::persist {

// clip((depth - d_min) / (d_max - d_min), 0, 1).
double depth_score(double mean_depth, const OisConfig& config);

// a * S_poc + (1 - a) * S_depth.
double object_integrity_score(double s_poc, double mean_depth, const OisConfig& config);

}  // namespace scoretrack::persist
