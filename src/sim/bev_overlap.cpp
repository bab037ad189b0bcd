#include "scoretrack/sim/bev_overlap.hpp"

#include <array>
#include <cmath>

#include "scoretrack/sim/portable_math.hpp"

namespace scoretrack::sim {
namespace {

// At most 8 vertices: a convex quadrilateral clipped by another one.
struct Polygon {
  std::array<Vec2, 8> v{};
  int n = 0;
};

Polygon corners(const BevRect& r) {
  const double c = pmath::cos(r.yaw), s = pmath::sin(r.yaw);
  const double hl = r.length / 2, hw = r.width / 2;
  Polygon p;
  p.n = 4;
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};  // counter-clockwise
  for (int i = 0; i < 4; ++i) {
    const double ax = sx[i] * hl, ay = sy[i] * hw;
    p.v[i] = {r.centre[0] + c * ax - s * ay, r.centre[1] + s * ax + c * ay};
  }
  return p;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Sutherland-Hodgman: keeps the part of `subject` left of the directed edge a->b.
Polygon clip(const Polygon& subject, const Vec2& a, const Vec2& b) {
  Polygon out;
  for (int i = 0; i < subject.n; ++i) {
    const Vec2& p = subject.v[i];
    const Vec2& q = subject.v[(i + 1) % subject.n];
    const double dp = cross(a, b, p), dq = cross(a, b, q);
    if (dp >= 0) out.v[out.n++] = p;
    if ((dp >= 0) != (dq >= 0)) {
      const double t = dp / (dp - dq);
      out.v[out.n++] = {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])};
    }
    if (out.n >= 7) break;  // cannot happen for two convex quadrilaterals; guards the array
  }
  return out;
}

double area(const Polygon& p) {
  double a = 0;
  for (int i = 0; i < p.n; ++i) {
    const Vec2& u = p.v[i];
    const Vec2& w = p.v[(i + 1) % p.n];
    a += u[0] * w[1] - u[1] * w[0];
  }
  return std::fabs(a) / 2;
}

}  // namespace

double bev_iou(const BevRect& a, const BevRect& b) {
  const double ra = (a.width + a.length) / 2, rb = (b.width + b.length) / 2;
  const double dx = a.centre[0] - b.centre[0], dy = a.centre[1] - b.centre[1];
  if (dx * dx + dy * dy > (ra + rb) * (ra + rb)) return 0.0;  // circumscribed circles apart
  Polygon inter = corners(a);
  const Polygon cb = corners(b);
  for (int i = 0; i < 4 && inter.n > 0; ++i) inter = clip(inter, cb.v[i], cb.v[(i + 1) % 4]);
  const double i_area = inter.n >= 3 ? area(inter) : 0.0;
  const double u_area = a.width * a.length + b.width * b.length - i_area;
  return u_area > 0 ? i_area / u_area : 0.0;
}

}  // namespace scoretrack::sim
