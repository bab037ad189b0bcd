// The filter equations of the Kalman tracker's motion models against hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scoretrack/sim/random.hpp"
#include "scoretrack/tracking/kalman/constant_velocity.hpp"
#include "scoretrack/tracking/kalman/ctrv.hpp"

namespace scoretrack::tracking::kalman {
namespace {

MotionNoise noise(double acc, double pos, double vel) {
  MotionNoise n;
  n.acceleration = acc;
  n.position = pos;
  n.velocity = vel;
  return n;
}

TEST(ConstantVelocityFilter, PredictAndUpdateMatchTheHandComputedCase) {
  // P0 = diag(1, 1, 4, 4); dt = 0.5, sigma_a = 2: per axis F P F^T = [[2, 2], [2, 4]] and
  // Q = [[0.0625, 0.25], [0.25, 1]].
  const MotionNoise n = noise(2.0, 1.0, 2.0);
  ConstantVelocityFilter f(ConstantVelocityFilter::initial_state({{0, 0}, {2, -1}, 0}, n, true), n, true);
  f.predict(0.5);
  EXPECT_DOUBLE_EQ(f.state().mean[0], 1.0);
  EXPECT_DOUBLE_EQ(f.state().mean[1], -0.5);
  EXPECT_DOUBLE_EQ(f.state().cov(0, 0), 2.0625);
  EXPECT_DOUBLE_EQ(f.state().cov(0, 2), 2.25);
  EXPECT_DOUBLE_EQ(f.state().cov(2, 2), 5.0);
  EXPECT_DOUBLE_EQ(f.state().cov(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(f.position_innovation_covariance()(0, 0), 3.0625);
  // S = [[3.0625, 2.25], [2.25, 9]] per axis, det 22.5: K = [[0.6, 0.1], [0.4, 0.4556]].
  f.update({{1.5, -0.5}, {2, -1}, 0});
  EXPECT_NEAR(f.state().mean[0], 1.3, 1e-12);
  EXPECT_NEAR(f.state().mean[2], 2.2, 1e-12);
  EXPECT_NEAR(f.state().mean[1], -0.5, 1e-12);
  EXPECT_NEAR(f.state().mean[3], -1.0, 1e-12);
  EXPECT_NEAR(f.state().cov(0, 0), 0.6, 1e-12);
  EXPECT_NEAR(f.state().cov(0, 2), 0.4, 1e-12);
  EXPECT_NEAR(f.state().cov(2, 2), 1.8222222222222222, 1e-12);
}

TEST(ConstantVelocityFilter, WithoutVelocityOnlyTheCentreIsMeasured) {
  // P0 = diag(1, 1, 100, 100), dt = 1, sigma_a small: the velocity is learned from two centres.
  const MotionNoise n = noise(1e-6, 1.0, 2.0);
  ConstantVelocityFilter f(ConstantVelocityFilter::initial_state({{0, 0}, {5, 5}, 0}, n, false), n, false);
  EXPECT_DOUBLE_EQ(f.state().mean[2], 0.0);  // born at rest: the detector's velocity is not used
  f.predict(1.0);
  // Prior x: pos var 1 + 100 = 101, cross 100, vel var 100; R = 1: K_pos = 101/102, K_vel = 100/102.
  f.update({{3, 0}, {100, 100}, 0});
  EXPECT_NEAR(f.state().mean[0], 3.0 * 101 / 102, 1e-9);
  EXPECT_NEAR(f.state().mean[2], 3.0 * 100 / 102, 1e-9);
  EXPECT_NEAR(f.state().mean[1], 0.0, 1e-12);
}

TEST(CtrvFilter, PropagatesAlongACircle) {
  // v = 2 m/s, omega = pi/2 rad/s for 1 s: a quarter circle of radius v / omega.
  CtrvFilter::Vector5d x;
  x << 0, 0, 0, 2, std::numbers::pi / 2;
  const auto y = CtrvFilter::propagate(x, 1.0);
  const double r = 2 / (std::numbers::pi / 2);
  EXPECT_NEAR(y[0], r, 1e-12);
  EXPECT_NEAR(y[1], r, 1e-12);
  EXPECT_NEAR(y[2], std::numbers::pi / 2, 1e-12);
  // Straight line when the turn rate vanishes.
  x << 1, 2, std::numbers::pi / 4, 4, 0;
  const auto z = CtrvFilter::propagate(x, 0.5);
  EXPECT_NEAR(z[0], 1 + 2 * std::cos(std::numbers::pi / 4), 1e-12);
  EXPECT_NEAR(z[1], 2 + 2 * std::sin(std::numbers::pi / 4), 1e-12);
}

TEST(CtrvFilter, JacobianMatchesCentralDifferences) {
  sim::Rng rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    CtrvFilter::Vector5d x;
    x << rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-3, 3), rng.uniform(-15, 15),
        trial % 5 == 0 ? 0.0 : rng.uniform(-1, 1);
    const double dt = rng.uniform(0.1, 1.0);
    const auto F = CtrvFilter::jacobian(x, dt);
    for (int k = 0; k < 5; ++k) {
      const double h = 1e-6;
      CtrvFilter::Vector5d a = x, b = x;
      a[k] += h;
      b[k] -= h;
      const CtrvFilter::Vector5d numeric =
          (CtrvFilter::propagate(a, dt) - CtrvFilter::propagate(b, dt)) / (2 * h);
      for (int r = 0; r < 5; ++r) EXPECT_NEAR(F(r, k), numeric[r], 1e-4) << "row " << r << " col " << k;
    }
  }
}

TEST(CtrvFilter, AFlippedHeadingIsTheSameHeading) {
  EXPECT_NEAR(heading_difference_mod_pi(std::numbers::pi + 0.1, 0.0), 0.1, 1e-12);
  EXPECT_NEAR(heading_difference_mod_pi(-0.2, 3.0), -0.2 - 3.0 + std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
  // A detection heading backwards (flipped box) with a backward velocity is a car reversing: negative speed.
  MotionNoise n = noise(1, 0.5, 1);
  const auto s = CtrvFilter::initial_state({{0, 0}, {-3, 0}, 0.0}, n, true);
  EXPECT_DOUBLE_EQ(s.mean[3], -3.0);
  CtrvFilter f(s, n, true);
  const auto before = f.state().mean;
  f.update({{0, 0}, {-3, 0}, std::numbers::pi});  // the same object, its box flipped
  EXPECT_NEAR(f.state().mean[2], before[2], 1e-12);
  EXPECT_NEAR(f.state().mean[3], before[3], 1e-12);
  EXPECT_LT(f.state().cov(2, 2), s.cov(2, 2));
}

TEST(CtrvFilter, AMeasurementAtThePredictionKeepsTheMeanAndShrinksTheCovariance) {
  MotionNoise n = noise(2, 0.5, 1);
  CtrvFilter f(CtrvFilter::initial_state({{10, 5}, {3, 4}, std::atan2(4.0, 3.0)}, n, true), n, true);
  f.predict(0.5);
  const auto prior = f.state();
  f.update({f.position(), f.velocity(), f.heading()});
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(f.state().mean[k], prior.mean[k], 1e-9);
    EXPECT_LE(f.state().cov(k, k), prior.cov(k, k) + 1e-12);
  }
  EXPECT_NEAR(f.velocity().x(), 3.0, 1e-9);
  EXPECT_NEAR(f.velocity().y(), 4.0, 1e-9);
}

}  // namespace
}  // namespace scoretrack::tracking::kalman
