#pragma once
// The position_update option: a stored object's box refined from all its associated observations, an
// S_obj-weighted mean of their centres and extents, so that its reprojection improves with every frame
// instead of staying that of the single best (often far and noisy) observation. The label and score rule
// of the paper is not affected: only the world box moves.
#include "scoretrack/persist/camera.hpp"
#include "scoretrack/persist/ois_config.hpp"

namespace scoretrack::persist {

class PositionEstimate {
 public:
  // weight: the observation's S_obj (a floor keeps the mean defined when every S_obj is 0).
  void add(const WorldBox& observation, double weight);
  // Two estimates of one object (a merge).
  void absorb(const PositionEstimate& other);
  WorldBox mean() const;

 private:
  double weight_ = 0.0;
  Eigen::Vector3d centre_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent_sum_ = Eigen::Vector3d::Zero();
};

// The box the map stores for an object: its best observation's (the paper) or the weighted mean.
WorldBox stored_box(PositionUpdate update, const WorldBox& best_observation, const PositionEstimate& all);

}  // namespace scoretrack::persist
