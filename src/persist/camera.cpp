#include "scoretrack/persist/camera.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace scoretrack::persist {

std::optional<ImageBox> project_box_bounds(const WorldBox& box, const Eigen::Isometry3d& camera_from_world,
                                           const Eigen::Matrix3d& K, double near_plane) {
  std::array<Eigen::Vector3d, 8> corners;
  const Eigen::Vector3d half = 0.5 * box.extent;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    corners[i] = camera_from_world * (box.center + sign.cwiseProduct(half));
  }
  double x1 = std::numeric_limits<double>::infinity(), y1 = x1;
  double x2 = -x1, y2 = -x1;
  bool any = false;
  const auto add = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d h = K * p;
    const double u = h.x() / h.z(), v = h.y() / h.z();
    x1 = std::min(x1, u), y1 = std::min(y1, v), x2 = std::max(x2, u), y2 = std::max(y2, v);
    any = true;
  };
  // The visible part of the box is a convex polytope whose vertices are the corners in front of the near
  // plane and the points where the box's edges cross it.
  for (const auto& p : corners)
    if (p.z() >= near_plane) add(p);
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int j = i | bit;
      if (j == i) continue;
      const Eigen::Vector3d& a = corners[i];
      const Eigen::Vector3d& b = corners[j];
      if ((a.z() < near_plane) == (b.z() < near_plane)) continue;
      const double t = (near_plane - a.z()) / (b.z() - a.z());
      Eigen::Vector3d p = a + t * (b - a);
      p.z() = near_plane;  // exact, whatever the rounding of t
      add(p);
    }
  }
  if (!any) return std::nullopt;
  return ImageBox{x1, y1, x2, y2};
}

Projection project_world_box(const WorldBox& box, const Eigen::Isometry3d& camera_from_world,
                             const CameraModel& camera, double near_plane) {
  const auto bounds = project_box_bounds(box, camera_from_world, camera.K, near_plane);
  if (!bounds) return {ProjectionStatus::behind_camera, {}};
  const auto clipped = clip_to_image(*bounds, camera.width, camera.height);
  if (!clipped) return {ProjectionStatus::outside_image, {}};
  return {ProjectionStatus::visible, *clipped};
}

}  // namespace scoretrack::persist
