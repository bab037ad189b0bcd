#include "scoretrack/persist/position_estimate.hpp"

#include <algorithm>

namespace scoretrack::persist {

void PositionEstimate::add(const WorldBox& observation, double weight) {
  const double w = std::max(weight, 1e-6);
  weight_ += w;
  centre_sum_ += w * observation.center;
  extent_sum_ += w * observation.extent;
}

void PositionEstimate::absorb(const PositionEstimate& other) {
  weight_ += other.weight_;
  centre_sum_ += other.centre_sum_;
  extent_sum_ += other.extent_sum_;
}

WorldBox PositionEstimate::mean() const {
  return {centre_sum_ / weight_, extent_sum_ / weight_};
}

WorldBox stored_box(PositionUpdate update, const WorldBox& best_observation, const PositionEstimate& all) {
  switch (update) {
    case PositionUpdate::best_observation:
      return best_observation;
    case PositionUpdate::weighted_mean:
      return all.mean();
  }
  return best_observation;
}

}  // namespace scoretrack::persist
