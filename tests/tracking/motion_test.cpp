#include "scoretrack/tracking/point_tracker.hpp"

#include <gtest/gtest.h>

namespace scoretrack::tracking {
namespace {

TEST(Motion, BackOffsetIsMinusVelocityTimesLag) {
  const Vec2 b = back_offset({10.0, -2.0}, 0.5);
  EXPECT_DOUBLE_EQ(b[0], -5.0);
  EXPECT_DOUBLE_EQ(b[1], 1.0);
}

TEST(Motion, CoastingMovesForwardByTheStoredOffset) {
  const Vec2 c = coast({15.2, 0.1}, {-5.0, 0.0});
  EXPECT_DOUBLE_EQ(c[0], 20.2);
  EXPECT_DOUBLE_EQ(c[1], 0.1);
}

TEST(Motion, BackprojectionFlavoursRoundAsTheirReferenceAndDifferSometimes) {
  int differences = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 ct{1000.0 + k * 0.0123456789, -300.0 - k * 0.987654321};
    const Vec2 back = back_offset({k * 0.031 - 7.0, 3.3 - k * 0.017}, 0.499921);
    const Point2f cp = back_projected_centre(ct, back, Backprojection::centerpoint);
    const Point2f cb = back_projected_centre(ct, back, Backprojection::cbmot);
    EXPECT_EQ(cp.x, static_cast<float>(ct[0] + static_cast<double>(static_cast<float>(back[0]))));
    EXPECT_EQ(cb.x, static_cast<float>(ct[0]) + static_cast<float>(back[0]));
    differences += (cp.x != cb.x) + (cp.y != cb.y);
  }
  // The choice matters: both formulas are needed to reproduce both references bit for bit.
  EXPECT_GT(differences, 0);
}

}  // namespace
}  // namespace scoretrack::tracking
