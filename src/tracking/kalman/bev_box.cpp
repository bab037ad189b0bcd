#include "scoretrack/tracking/kalman/bev_box.hpp"

#include <algorithm>
#include <cmath>

namespace scoretrack::tracking::kalman {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

double yaw_of(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

Quat quat_of_yaw(double yaw) {
  return {std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)};
}

BevBox bev_of(const Box& box) {
  return {{box.translation[0], box.translation[1]}, box.size[1], box.size[0], yaw_of(box.rotation)};
}

std::array<Eigen::Vector2d, 4> corners(const BevBox& b) {
  const Eigen::Vector2d along = Eigen::Vector2d(std::cos(b.yaw), std::sin(b.yaw)) * (b.length / 2);
  const Eigen::Vector2d across = Eigen::Vector2d(-std::sin(b.yaw), std::cos(b.yaw)) * (b.width / 2);
  return {b.centre - along - across, b.centre + along - across, b.centre + along + across,
          b.centre - along + across};
}

double polygon_area(const std::vector<Eigen::Vector2d>& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return twice / 2;
}

std::vector<Eigen::Vector2d> clip_convex(std::vector<Eigen::Vector2d> subject,
                                         const std::vector<Eigen::Vector2d>& clip) {
  std::vector<Eigen::Vector2d> next;
  for (std::size_t e = 0; e < clip.size() && !subject.empty(); ++e) {
    const Eigen::Vector2d& a = clip[e];
    const Eigen::Vector2d& b = clip[(e + 1) % clip.size()];
    next.clear();
    for (std::size_t i = 0; i < subject.size(); ++i) {
      const Eigen::Vector2d& p = subject[i];
      const Eigen::Vector2d& q = subject[(i + 1) % subject.size()];
      const double sp = cross(a, b, p);  // >= 0: inside (left of the edge a -> b)
      const double sq = cross(a, b, q);
      if (sp >= 0) next.push_back(p);
      if ((sp >= 0) != (sq >= 0)) next.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    subject.swap(next);
  }
  return subject;
}

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

Overlap overlap(const BevBox& a, const BevBox& b) {
  const auto ca = corners(a);
  const auto cb = corners(b);
  std::vector<Eigen::Vector2d> pa(ca.begin(), ca.end());
  std::vector<Eigen::Vector2d> pb(cb.begin(), cb.end());
  Overlap o;
  const double area_a = a.length * a.width;
  const double area_b = b.length * b.width;
  o.intersection = std::max(0.0, polygon_area(clip_convex(pa, pb)));
  o.union_area = area_a + area_b - o.intersection;
  std::vector<Eigen::Vector2d> all = pa;
  all.insert(all.end(), pb.begin(), pb.end());
  o.hull = std::max(polygon_area(convex_hull(std::move(all))), o.union_area);
  return o;
}

}  // namespace scoretrack::tracking::kalman
