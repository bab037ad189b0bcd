#pragma once
// Overlap measures of two world-axis-aligned 3-D boxes (the stored boxes of the object map).
#include "scoretrack/persist/camera.hpp"

namespace scoretrack::persist {

// Intersection volume over union volume; 0 when the boxes do not overlap or either has no volume.
double iou_3d(const WorldBox& a, const WorldBox& b);

// sqrt(sum over the axes of (centre difference / mean edge length)^2): 0 for equal centres, 1 when the boxes
// touch face to face along one axis with equal extents.
double relative_centre_distance(const WorldBox& a, const WorldBox& b);

// The box with every edge at least min_extent long (same centre): the 3-D tests' allowance for centroid noise
// on thin objects (a tv 10 cm deep under 5 cm of noise).
WorldBox with_min_extent(const WorldBox& box, double min_extent);

// Half the box's space diagonal: no point of the box is farther than this from its centre.
double half_diagonal(const WorldBox& box);

}  // namespace scoretrack::persist
