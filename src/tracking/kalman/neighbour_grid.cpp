#include "scoretrack/tracking/kalman/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace scoretrack::tracking::kalman {

NeighbourGrid::NeighbourGrid(std::span<const Eigen::Vector2d> points, double radius)
    : points_(points), radius_(radius) {
  cells_.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [cx, cy] = cell(points[i]);
    cells_.emplace_back(key(cx, cy), static_cast<int>(i));
  }
  std::sort(cells_.begin(), cells_.end());
}

std::pair<std::int64_t, std::int64_t> NeighbourGrid::cell(const Eigen::Vector2d& p) const {
  return {static_cast<std::int64_t>(std::floor(p.x() / radius_)),
          static_cast<std::int64_t>(std::floor(p.y() / radius_))};
}

std::vector<int> NeighbourGrid::within(const Eigen::Vector2d& q) const {
  std::vector<int> out;
  const auto [cx, cy] = cell(q);
  for (std::int64_t dx = -1; dx <= 1; ++dx) {
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      const std::int64_t k = key(cx + dx, cy + dy);
      auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(k, -1));
      for (; it != cells_.end() && it->first == k; ++it) {
        if ((points_[static_cast<std::size_t>(it->second)] - q).norm() <= radius_) out.push_back(it->second);
      }
    }
  }
  // Distinct cells can share a hash key; the distance test above keeps the answer exact, dedupe here.
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace scoretrack::tracking::kalman
