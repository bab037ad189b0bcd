#include "scoretrack/tracking/kalman/constant_velocity.hpp"

namespace scoretrack::tracking::kalman {

ConstantVelocityFilter::State ConstantVelocityFilter::initial_state(const Measurement& z,
                                                                    const MotionNoise& noise,
                                                                    bool use_velocity) {
  State s;
  const double pos_var = noise.position * noise.position;
  const double vel_var =
      use_velocity ? noise.velocity * noise.velocity : kUnmeasuredVelocityStd * kUnmeasuredVelocityStd;
  s.mean << z.position, (use_velocity ? z.velocity : Eigen::Vector2d::Zero());
  s.cov = Eigen::Vector4d(pos_var, pos_var, vel_var, vel_var).asDiagonal();
  return s;
}

Eigen::Matrix4d ConstantVelocityFilter::transition(double dt) {
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = dt;
  F(1, 3) = dt;
  return F;
}

Eigen::Matrix4d ConstantVelocityFilter::process_noise(double dt, double acceleration_std) {
  // Piecewise-constant white acceleration: G = (dt^2/2, dt) per axis, Q = G G^T sigma_a^2.
  const double q = acceleration_std * acceleration_std;
  const double a = dt * dt * dt * dt / 4 * q, b = dt * dt * dt / 2 * q, c = dt * dt * q;
  Eigen::Matrix4d Q;
  Q << a, 0, b, 0,  //
      0, a, 0, b,   //
      b, 0, c, 0,   //
      0, b, 0, c;
  return Q;
}

void ConstantVelocityFilter::predict(double dt) {
  const Eigen::Matrix4d F = transition(dt);
  state_ = predicted<4>(F * state_.mean, state_.cov, F, process_noise(dt, noise_.acceleration));
}

void ConstantVelocityFilter::update(const Measurement& z) {
  const double rp = noise_.position * noise_.position;
  if (use_velocity_) {
    const double rv = noise_.velocity * noise_.velocity;
    Eigen::Vector4d measured;
    measured << z.position, z.velocity;
    const Eigen::Matrix4d R = Eigen::Vector4d(rp, rp, rv, rv).asDiagonal();
    state_ = updated<4, 4>(state_, measured - state_.mean, Eigen::Matrix4d::Identity(), R);
  } else {
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H(0, 0) = H(1, 1) = 1;
    const Eigen::Matrix2d R = Eigen::Vector2d(rp, rp).asDiagonal();
    state_ = updated<4, 2>(state_, z.position - state_.mean.head<2>(), H, R);
  }
}

Eigen::Matrix2d ConstantVelocityFilter::position_innovation_covariance() const {
  return state_.cov.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * (noise_.position * noise_.position);
}

}  // namespace scoretrack::tracking::kalman
