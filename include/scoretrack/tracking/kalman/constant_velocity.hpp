#pragma once
// Constant velocity in the plane: state (x, y, vx, vy), linear; white-acceleration process noise.
#include "scoretrack/tracking/kalman/gaussian_motion_filter.hpp"

namespace scoretrack::tracking::kalman {

class ConstantVelocityFilter final : public GaussianMotionFilter<ConstantVelocityFilter, 4> {
 public:
  using GaussianMotionFilter::GaussianMotionFilter;

  static State initial_state(const Measurement& z, const MotionNoise& noise, bool use_velocity);
  // F and Q of a step of dt seconds.
  static Eigen::Matrix4d transition(double dt);
  static Eigen::Matrix4d process_noise(double dt, double acceleration_std);

  void predict(double dt) override;
  void update(const Measurement& z) override;
  Eigen::Vector2d velocity() const override { return state_.mean.tail<2>(); }
  double heading() const override { return 0.0; }  // a straight line: the box keeps its heading
  Eigen::Matrix2d position_innovation_covariance() const override;
};

using ConstantVelocityModel = FilterMotionModel<ConstantVelocityFilter>;

}  // namespace scoretrack::tracking::kalman
