#include "scoretrack/tracking/kalman/ctrv.hpp"

#include <cmath>
#include <numbers>

namespace scoretrack::tracking::kalman {
namespace {

// Below this turn rate the closed form divides by ~0: the straight-line limit is used instead.
constexpr double kStraight = 1e-4;

}  // namespace

double wrap_angle(double a) {
  a = std::fmod(a + std::numbers::pi, 2 * std::numbers::pi);
  if (a < 0) a += 2 * std::numbers::pi;
  return a - std::numbers::pi;
}

double heading_difference_mod_pi(double a, double b) {
  double d = std::fmod(a - b + std::numbers::pi / 2, std::numbers::pi);
  if (d < 0) d += std::numbers::pi;
  return d - std::numbers::pi / 2;
}

CtrvFilter::State CtrvFilter::initial_state(const Measurement& z, const MotionNoise& noise,
                                            bool use_velocity) {
  State s;
  const double theta = z.yaw;
  // Signed speed along the box heading: a flipped heading becomes a negative speed.
  const double v = use_velocity ? z.velocity.x() * std::cos(theta) + z.velocity.y() * std::sin(theta) : 0.0;
  const double vel_std = use_velocity ? noise.velocity : kUnmeasuredVelocityStd;
  s.mean << z.position, theta, v, 0.0;
  Vector5d var;
  var << noise.position * noise.position, noise.position * noise.position, noise.yaw * noise.yaw,
      vel_std * vel_std, noise.initial_yaw_rate * noise.initial_yaw_rate;
  s.cov = var.asDiagonal();
  return s;
}

CtrvFilter::Vector5d CtrvFilter::propagate(const Vector5d& x, double dt) {
  const double theta = x[2], v = x[3], w = x[4];
  Vector5d out = x;
  if (std::abs(w) > kStraight) {
    out[0] += v / w * (std::sin(theta + w * dt) - std::sin(theta));
    out[1] += v / w * (std::cos(theta) - std::cos(theta + w * dt));
  } else {
    // Second-order expansion of the closed form in omega: continuous with it and with the Jacobian.
    out[0] += v * dt * (std::cos(theta) - std::sin(theta) * w * dt / 2);
    out[1] += v * dt * (std::sin(theta) + std::cos(theta) * w * dt / 2);
  }
  out[2] = theta + w * dt;
  return out;
}

CtrvFilter::Matrix5d CtrvFilter::jacobian(const Vector5d& x, double dt) {
  const double theta = x[2], v = x[3], w = x[4];
  Matrix5d F = Matrix5d::Identity();
  if (std::abs(w) > kStraight) {
    const double s0 = std::sin(theta), c0 = std::cos(theta);
    const double s1 = std::sin(theta + w * dt), c1 = std::cos(theta + w * dt);
    F(0, 2) = v / w * (c1 - c0);
    F(0, 3) = (s1 - s0) / w;
    F(0, 4) = v * dt * c1 / w - v * (s1 - s0) / (w * w);
    F(1, 2) = v / w * (s1 - s0);
    F(1, 3) = (c0 - c1) / w;
    F(1, 4) = v * dt * s1 / w - v * (c0 - c1) / (w * w);
  } else {
    const double s0 = std::sin(theta), c0 = std::cos(theta);
    F(0, 2) = -v * s0 * dt;
    F(0, 3) = c0 * dt;
    F(0, 4) = -v * s0 * dt * dt / 2;  // the limit of the closed form as omega -> 0
    F(1, 2) = v * c0 * dt;
    F(1, 3) = s0 * dt;
    F(1, 4) = v * c0 * dt * dt / 2;
  }
  F(2, 4) = dt;
  return F;
}

CtrvFilter::Matrix5d CtrvFilter::process_noise(const Vector5d& x, double dt, const MotionNoise& noise) {
  // White longitudinal acceleration and turn-rate acceleration, integrated over the step.
  Eigen::Matrix<double, 5, 2> G = Eigen::Matrix<double, 5, 2>::Zero();
  G(0, 0) = dt * dt / 2 * std::cos(x[2]);
  G(1, 0) = dt * dt / 2 * std::sin(x[2]);
  G(2, 1) = dt * dt / 2;
  G(3, 0) = dt;
  G(4, 1) = dt;
  const Eigen::Vector2d q(noise.acceleration * noise.acceleration,
                          noise.yaw_acceleration * noise.yaw_acceleration);
  return G * q.asDiagonal() * G.transpose();
}

void CtrvFilter::predict(double dt) {
  const Vector5d& x = state_.mean;
  Vector5d next = propagate(x, dt);
  next[2] = wrap_angle(next[2]);
  state_ = predicted<5>(next, state_.cov, jacobian(x, dt), process_noise(x, dt, noise_));
}

Eigen::Vector2d CtrvFilter::velocity() const {
  return state_.mean[3] * Eigen::Vector2d(std::cos(state_.mean[2]), std::sin(state_.mean[2]));
}

void CtrvFilter::update(const Measurement& z) {
  const Vector5d& x = state_.mean;
  const double c = std::cos(x[2]), s = std::sin(x[2]), v = x[3];
  const double rp = noise_.position * noise_.position, ry = noise_.yaw * noise_.yaw;
  if (use_velocity_) {
    // z = (x, y, v cos theta, v sin theta, theta)
    Eigen::Matrix<double, 5, 5> H = Eigen::Matrix<double, 5, 5>::Zero();
    H(0, 0) = H(1, 1) = 1;
    H(2, 2) = -v * s;
    H(2, 3) = c;
    H(3, 2) = v * c;
    H(3, 3) = s;
    H(4, 2) = 1;
    Vector5d y;
    y << z.position - x.head<2>(), z.velocity.x() - v * c, z.velocity.y() - v * s,
        heading_difference_mod_pi(z.yaw, x[2]);
    const double rv = noise_.velocity * noise_.velocity;
    Vector5d r;
    r << rp, rp, rv, rv, ry;
    state_ = updated<5, 5>(state_, y, H, Matrix5d(r.asDiagonal()));
  } else {
    Eigen::Matrix<double, 3, 5> H = Eigen::Matrix<double, 3, 5>::Zero();
    H(0, 0) = H(1, 1) = H(2, 2) = 1;
    Eigen::Vector3d y;
    y << z.position - x.head<2>(), heading_difference_mod_pi(z.yaw, x[2]);
    state_ = updated<5, 3>(state_, y, H, Eigen::Matrix3d(Eigen::Vector3d(rp, rp, ry).asDiagonal()));
  }
  state_.mean[2] = wrap_angle(state_.mean[2]);
}

Eigen::Matrix2d CtrvFilter::position_innovation_covariance() const {
  return state_.cov.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * (noise_.position * noise_.position);
}

}  // namespace scoretrack::tracking::kalman
