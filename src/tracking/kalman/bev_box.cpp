#include "scoretrack/tracking/kalman/bev_box.hpp"

#include <algorithm>
#include <cmath>

namespace scoretrack::tracking::kalman {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

Quat unit_quaternion(const Quat& rotation) {
  Quat q = rotation;
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (norm != 1.0) {
    for (double& c : q) c /= norm;
  }
  return q;
}

double yaw_of(const Quat& rotation) {
  // Boxes keep their quaternions as read (CenterPoint's are off unit length by up to ~1e-6); the heading
  // formula below assumes a unit quaternion, so it works on a normalised copy.
  const Quat q = unit_quaternion(rotation);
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

namespace {

// The same algorithms on fixed-capacity polygons: the per-pair costs of association run without the heap.
// Two quadrilaterals clip to at most 8 vertices; the hull of 8 points has at most 8.
struct SmallPolygon {
  std::array<Eigen::Vector2d, 16> p;
  int n = 0;
};

double area(const SmallPolygon& poly) {
  double twice = 0;
  for (int i = 0; i < poly.n; ++i) {
    const auto& a = poly.p[static_cast<std::size_t>(i)];
    const auto& b = poly.p[static_cast<std::size_t>((i + 1) % poly.n)];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return twice / 2;
}

SmallPolygon clip(SmallPolygon subject, const std::array<Eigen::Vector2d, 4>& clip_ccw) {
  SmallPolygon next;
  for (std::size_t e = 0; e < 4 && subject.n > 0; ++e) {
    const Eigen::Vector2d& a = clip_ccw[e];
    const Eigen::Vector2d& b = clip_ccw[(e + 1) % 4];
    next.n = 0;
    for (int i = 0; i < subject.n; ++i) {
      const Eigen::Vector2d& p = subject.p[static_cast<std::size_t>(i)];
      const Eigen::Vector2d& q = subject.p[static_cast<std::size_t>((i + 1) % subject.n)];
      const double sp = cross(a, b, p);
      const double sq = cross(a, b, q);
      if (sp >= 0 && next.n < 16) next.p[static_cast<std::size_t>(next.n++)] = p;
      if ((sp >= 0) != (sq >= 0) && next.n < 16)
        next.p[static_cast<std::size_t>(next.n++)] = p + (q - p) * (sp / (sp - sq));
    }
    subject = next;
  }
  return subject;
}

double hull_area(std::array<Eigen::Vector2d, 8> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  SmallPolygon hull;
  int k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull.p[static_cast<std::size_t>(k - 2)], hull.p[static_cast<std::size_t>(k - 1)],
                           pts[i]) <= 0)
      --k;
    hull.p[static_cast<std::size_t>(k++)] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = static_cast<std::size_t>(k) + 1; i-- > 0;) {
    while (static_cast<std::size_t>(k) >= lower &&
           cross(hull.p[static_cast<std::size_t>(k - 2)], hull.p[static_cast<std::size_t>(k - 1)], pts[i]) <=
               0)
      --k;
    hull.p[static_cast<std::size_t>(k++)] = pts[i];
  }
  hull.n = k - 1;
  return area(hull);
}

}  // namespace

Overlap overlap(const BevBox& a, const BevBox& b) {
  const auto ca = corners(a);
  const auto cb = corners(b);
  Overlap o;
  const double area_a = a.length * a.width;
  const double area_b = b.length * b.width;
  // Boxes whose centres are farther apart than their half diagonals together cannot intersect.
  const double reach = (std::hypot(a.length, a.width) + std::hypot(b.length, b.width)) / 2;
  if ((a.centre - b.centre).norm() < reach) {
    SmallPolygon subject;
    for (const auto& c : ca) subject.p[static_cast<std::size_t>(subject.n++)] = c;
    o.intersection = std::max(0.0, area(clip(subject, cb)));
  }
  o.union_area = area_a + area_b - o.intersection;
  std::array<Eigen::Vector2d, 8> all;
  std::copy(ca.begin(), ca.end(), all.begin());
  std::copy(cb.begin(), cb.end(), all.begin() + 4);
  o.hull = std::max(hull_area(all), o.union_area);
  return o;
}

}  // namespace scoretrack::tracking::kalman
