#pragma once
// The tune searches' test objective: separable, smooth, with a known optimum per class (r_pos at
// 0.2 x (class index + 1) m, the decay at 0.3; each class's score peaks at 1).
#include <cmath>
#include <vector>

#include "scoretrack/tune/coordinate_search.hpp"

namespace scoretrack::tune::testing {

inline tracking::TrackerConfig kalman_base() {
  return *tracking::preset("scoretrack");
}

constexpr double optimum_r_pos(std::size_t c) {
  return 0.2 * (c + 1);
}

inline Score objective(const tracking::TrackerConfig& config) {
  Score s;
  const double decay_term = std::pow(config.decay - 0.3, 2);
  double sum = 0;
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const double r = config.kalman.classes[c].noise.position;
    s.classes[c] = 1.0 - std::pow(std::log(r / optimum_r_pos(c)), 2) - decay_term;
    sum += s.classes[c];
  }
  s.overall = sum / kNumTrackingClasses;
  return s;
}

inline const std::vector<SearchKey> kKeys = {{"kalman.r_pos", true, true, 2.0, 0.02, 20.0},
                                             {"decay", false, false, 0.05, 0.0, 0.5}};

}  // namespace scoretrack::tune::testing
