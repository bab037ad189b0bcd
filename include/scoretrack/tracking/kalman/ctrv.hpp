#pragma once
// Constant turn rate and velocity (CTRV): state (x, y, heading theta, speed v, turn rate omega), an
// extended Kalman filter. Measured: centre, velocity (v cos theta, v sin theta) and the box heading, whose
// innovation is taken modulo pi (a detector's heading can be flipped; a negative speed is reversing).
#include "scoretrack/tracking/kalman/gaussian_motion_filter.hpp"

namespace scoretrack::tracking::kalman {

class CtrvFilter final : public GaussianMotionFilter<CtrvFilter, 5> {
 public:
  using Vector5d = Eigen::Matrix<double, 5, 1>;
  using Matrix5d = Eigen::Matrix<double, 5, 5>;
  using GaussianMotionFilter::GaussianMotionFilter;

  static State initial_state(const Measurement& z, const MotionNoise& noise, bool use_velocity);
  // The motion function, its Jacobian and the process noise of a step of dt seconds.
  static Vector5d propagate(const Vector5d& x, double dt);
  static Matrix5d jacobian(const Vector5d& x, double dt);
  static Matrix5d process_noise(const Vector5d& x, double dt, const MotionNoise& noise);

  void predict(double dt) override;
  void update(const Measurement& z) override;
  Eigen::Vector2d velocity() const override;
  double heading() const override { return state_.mean[2]; }
  Eigen::Matrix2d position_innovation_covariance() const override;
};

using CtrvModel = FilterMotionModel<CtrvFilter>;

// a - b wrapped into [-pi/2, pi/2): headings equal up to a flip are the same.
double heading_difference_mod_pi(double a, double b);
double wrap_angle(double a);  // into [-pi, pi)

}  // namespace scoretrack::tracking::kalman
