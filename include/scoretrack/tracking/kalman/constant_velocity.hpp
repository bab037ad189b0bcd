#pragma once
// Constant velocity in the plane: state (x, y, vx, vy), linear; white-acceleration process noise.
#include "scoretrack/tracking/kalman/kalman_filter.hpp"
#include "scoretrack/tracking/kalman/motion_model.hpp"

namespace scoretrack::tracking::kalman {

class ConstantVelocityFilter final : public MotionFilter {
 public:
  using State = Gaussian<4>;
  ConstantVelocityFilter(State state, MotionNoise noise, bool use_velocity)
      : state_(std::move(state)), noise_(noise), use_velocity_(use_velocity) {}

  static State initial_state(const Measurement& z, const MotionNoise& noise, bool use_velocity);
  // F and Q of a step of dt seconds.
  static Eigen::Matrix4d transition(double dt);
  static Eigen::Matrix4d process_noise(double dt, double acceleration_std);

  std::unique_ptr<MotionFilter> clone() const override {
    return std::make_unique<ConstantVelocityFilter>(*this);
  }
  void predict(double dt) override;
  void update(const Measurement& z) override;
  Eigen::Vector2d position() const override { return state_.mean.head<2>(); }
  Eigen::Vector2d velocity() const override { return state_.mean.tail<2>(); }
  double heading() const override { return 0.0; }  // a straight line: the box keeps its heading
  Eigen::Matrix2d position_innovation_covariance() const override;
  const State& state() const { return state_; }

 private:
  State state_;
  MotionNoise noise_;
  bool use_velocity_;
};

class ConstantVelocityModel final : public MotionModel {
 public:
  ConstantVelocityModel(MotionNoise noise, bool use_velocity) : noise_(noise), use_velocity_(use_velocity) {}
  std::unique_ptr<MotionFilter> start(const Measurement& first) const override;

 private:
  MotionNoise noise_;
  bool use_velocity_;
};

}  // namespace scoretrack::tracking::kalman
