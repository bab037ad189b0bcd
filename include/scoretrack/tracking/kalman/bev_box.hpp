#pragma once
// Oriented boxes in the bird's-eye view and their exact overlap: the intersection of two rectangles by
// convex polygon clipping, their union, and the convex hull of both for the generalised IoU.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "scoretrack/core/box.hpp"

namespace scoretrack::tracking::kalman {

struct BevBox {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double length = 0;  // along the heading
  double width = 0;
  double yaw = 0;  // heading, radians, counter-clockwise from +x
};

// The quaternion divided by its norm (unchanged when the norm is exactly 1).
Quat unit_quaternion(const Quat& rotation);
// Heading of a nuScenes rotation quaternion (w, x, y, z) about the vertical axis (of its unit copy).
double yaw_of(const Quat& q);
// The quaternion of a rotation by `yaw` about the vertical axis.
Quat quat_of_yaw(double yaw);
// A submission box seen from above: nuScenes sizes are (w, l, h).
BevBox bev_of(const Box& box);

// Corners in counter-clockwise order.
std::array<Eigen::Vector2d, 4> corners(const BevBox& b);

// Area of a simple polygon (shoelace formula; positive when counter-clockwise).
double polygon_area(const std::vector<Eigen::Vector2d>& polygon);
// The part of a polygon inside a convex counter-clockwise polygon (Sutherland-Hodgman clipping).
std::vector<Eigen::Vector2d> clip_convex(std::vector<Eigen::Vector2d> subject,
                                         const std::vector<Eigen::Vector2d>& clip);
// Convex hull in counter-clockwise order (Andrew's monotone chain).
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

struct Overlap {
  double intersection = 0;
  double union_area = 0;
  double hull = 0;  // area of the smallest convex polygon holding both boxes
  double iou() const { return union_area > 0 ? intersection / union_area : 0.0; }
  // Rezatofighi et al. 2019: IoU - (hull - union) / hull, in [-1, 1].
  double giou() const { return hull > 0 ? iou() - (hull - union_area) / hull : 0.0; }
};

Overlap overlap(const BevBox& a, const BevBox& b);

}  // namespace scoretrack::tracking::kalman
