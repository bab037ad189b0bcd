#include "scoretrack/sim/bev_overlap.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scoretrack/sim/random.hpp"

namespace {

using scoretrack::sim::bev_iou;
using scoretrack::sim::BevRect;

bool inside(const BevRect& r, double x, double y) {
  const double dx = x - r.centre[0], dy = y - r.centre[1];
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  const double along = c * dx + s * dy, across = -s * dx + c * dy;
  return std::fabs(along) <= r.length / 2 && std::fabs(across) <= r.width / 2;
}

// Brute force: the share of a fine grid's cells covered by both over those covered by either.
double grid_iou(const BevRect& a, const BevRect& b) {
  const double step = 0.02;
  long both = 0, either = 0;
  for (double x = -8; x < 8; x += step) {
    for (double y = -8; y < 8; y += step) {
      const bool ia = inside(a, x, y), ib = inside(b, x, y);
      both += ia && ib;
      either += ia || ib;
    }
  }
  return either ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
}

TEST(BevOverlap, IdenticalBoxesOverlapFully) {
  const BevRect r{{1, 2}, 1.9, 4.6, 0.3};
  EXPECT_NEAR(bev_iou(r, r), 1.0, 1e-12);
}

TEST(BevOverlap, AxisAlignedHalfShiftIsOneThird) {
  const BevRect a{{0, 0}, 2, 4, 0}, b{{2, 0}, 2, 4, 0};  // overlap 2x2 of union 8+8-4
  EXPECT_NEAR(bev_iou(a, b), 4.0 / 12.0, 1e-12);
}

TEST(BevOverlap, FarApartBoxesDoNotOverlap) {
  EXPECT_EQ(bev_iou({{0, 0}, 2, 4, 0}, {{10, 0}, 2, 4, 1}), 0.0);
}

TEST(BevOverlap, AgreesWithGridSamplingOnRandomBoxes) {
  scoretrack::sim::Rng rng(7);
  for (int i = 0; i < 25; ++i) {
    const BevRect a{{rng.uniform(-1, 1), rng.uniform(-1, 1)},
                    rng.uniform(0.5, 3),
                    rng.uniform(0.5, 6),
                    rng.uniform(-3.14, 3.14)};
    const BevRect b{{rng.uniform(-2, 2), rng.uniform(-2, 2)},
                    rng.uniform(0.5, 3),
                    rng.uniform(0.5, 6),
                    rng.uniform(-3.14, 3.14)};
    EXPECT_NEAR(bev_iou(a, b), grid_iou(a, b), 0.015) << "case " << i;
  }
}

}  // namespace
