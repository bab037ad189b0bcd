#pragma once
// Pair costs of the Kalman tracker (lower is better; a pair is allowed when cost <= the class gate). A new
// cost is a new class registered by name in association_cost.cpp.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "scoretrack/tracking/kalman/bev_box.hpp"

namespace scoretrack::tracking::kalman {

// A tracklet as association sees it: its predicted box and the inverse of the covariance of its predicted
// centre measurement.
struct TrackView {
  BevBox box;
  Eigen::Matrix2d innovation_information = Eigen::Matrix2d::Identity();
};

struct DetectionView {
  BevBox box;
  double score = 0;
};

class AssociationCost {
 public:
  virtual ~AssociationCost() = default;
  virtual double cost(const TrackView& track, const DetectionView& detection) const = 0;
};

// "centre": centre distance (m); "mahalanobis": squared Mahalanobis distance of the centre under the
// predicted innovation covariance; "iou": 1 - BEV IoU; "giou": 1 - BEV GIoU (in [0, 2]).
std::unique_ptr<AssociationCost> make_cost(std::string_view name);
std::vector<std::string> cost_names();

}  // namespace scoretrack::tracking::kalman
