#pragma once
// A uniform grid over points in the plane: which points lie within a radius of a query, looking at the
// 3 x 3 cells around it only (cells are the radius wide).
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace scoretrack::tracking::kalman {

class NeighbourGrid {
 public:
  NeighbourGrid(std::span<const Eigen::Vector2d> points, double radius);
  // Indices of the points within `radius` of q (inclusive), ascending.
  std::vector<int> within(const Eigen::Vector2d& q) const;

 private:
  std::int64_t key(std::int64_t cx, std::int64_t cy) const { return cx * 2654435761LL ^ cy; }
  std::pair<std::int64_t, std::int64_t> cell(const Eigen::Vector2d& p) const;
  std::span<const Eigen::Vector2d> points_;
  double radius_;
  std::vector<std::pair<std::int64_t, int>> cells_;  // (cell key, point index), sorted
};

}  // namespace scoretrack::tracking::kalman
