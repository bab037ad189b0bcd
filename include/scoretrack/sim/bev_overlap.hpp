#pragma once
// Overlap of two boxes seen from above (rotated rectangles), for the simulated detector's non-maximum
// suppression. Only + - * / are used after the corners are built, so the result is the same on every
// platform (the simulator's determinism rule).
#include "scoretrack/core/box.hpp"

namespace scoretrack::sim {

struct BevRect {
  Vec2 centre;
  double width;   // across the heading
  double length;  // along the heading
  double yaw;
};

// Intersection over union of the two rectangles' areas, in [0, 1].
double bev_iou(const BevRect& a, const BevRect& b);

}  // namespace scoretrack::sim
