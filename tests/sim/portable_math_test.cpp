#include "scoretrack/sim/portable_math.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace scoretrack::sim {
namespace {

TEST(PortableMath, AgreesWithLibmToNearFullPrecision) {
  for (double x = -30.0; x <= 30.0; x += 0.0137) {
    EXPECT_NEAR(pmath::exp(x), std::exp(x), 4e-15 * std::exp(x)) << x;
    EXPECT_NEAR(pmath::sin(x), std::sin(x), 4e-15) << x;
    EXPECT_NEAR(pmath::cos(x), std::cos(x), 4e-15) << x;
    EXPECT_NEAR(pmath::atan(x), std::atan(x), 4e-15) << x;
    EXPECT_NEAR(pmath::atan2(x, 1.7), std::atan2(x, 1.7), 4e-15) << x;
    EXPECT_NEAR(pmath::atan2(-1.3, x), std::atan2(-1.3, x), 4e-15) << x;
  }
  for (double x = 1e-12; x < 1e12; x *= 1.37)
    EXPECT_NEAR(pmath::log(x), std::log(x), 4e-15 * std::fabs(std::log(x)) + 1e-15) << x;
  EXPECT_EQ(pmath::log(1.0), 0.0);
  EXPECT_EQ(pmath::exp(0.0), 1.0);
}

TEST(PortableMath, WrapAngleLandsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(pmath::wrap_angle(3 * pmath::kPi), pmath::kPi);
  EXPECT_DOUBLE_EQ(pmath::wrap_angle(-pmath::kPi), pmath::kPi);
  EXPECT_NEAR(pmath::wrap_angle(7.0), 7.0 - 2 * pmath::kPi, 1e-15);
}

}  // namespace
}  // namespace scoretrack::sim
