#include "scoretrack/persist/box_overlap_3d.hpp"

#include <algorithm>
#include <cmath>

namespace scoretrack::persist {

double iou_3d(const WorldBox& a, const WorldBox& b) {
  double intersection = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double lo = std::max(a.center[i] - 0.5 * a.extent[i], b.center[i] - 0.5 * b.extent[i]);
    const double hi = std::min(a.center[i] + 0.5 * a.extent[i], b.center[i] + 0.5 * b.extent[i]);
    if (!(hi > lo)) return 0.0;
    intersection *= hi - lo;
  }
  const double va = a.extent.prod(), vb = b.extent.prod();
  const double united = va + vb - intersection;
  return united > 0.0 ? intersection / united : 0.0;
}

double relative_centre_distance(const WorldBox& a, const WorldBox& b) {
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double scale = 0.5 * (a.extent[i] + b.extent[i]);
    const double d = (a.center[i] - b.center[i]) / scale;
    sum += d * d;
  }
  return std::sqrt(sum);
}

WorldBox with_min_extent(const WorldBox& box, double min_extent) {
  return {box.center, box.extent.cwiseMax(min_extent)};
}

double half_diagonal(const WorldBox& box) {
  return 0.5 * box.extent.norm();
}

}  // namespace scoretrack::persist
