#pragma once
// Motion models of the Kalman tracker. A MotionModel (one per class, holding that class's noise) starts a
// MotionFilter for each new tracklet; the filter owns the tracklet's state estimate. A new model is a new
// pair of classes registered by name in motion_model_registry.cpp; the tracker only sees these interfaces.
#include <Eigen/Core>
#include <memory>

namespace scoretrack::tracking::kalman {

// What one detection tells a filter (global frame).
struct Measurement {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // the detector's velocity estimate
  double yaw = 0;                                      // box heading (ambiguous by pi for the detector)
};

// Per-class noise (standard deviations).
struct MotionNoise {
  double acceleration = 2.0;      // m/s^2, white acceleration of the process
  double yaw_acceleration = 1;    // rad/s^2, white change of the turn rate (turning models)
  double position = 0.5;          // m, measured centre
  double velocity = 1.0;          // m/s, measured velocity
  double yaw = 0.3;               // rad, measured heading (turning models)
  double initial_yaw_rate = 0.3;  // rad/s, prior of the turn rate at birth (turning models)
};

class MotionFilter {
 public:
  virtual ~MotionFilter() = default;
  virtual std::unique_ptr<MotionFilter> clone() const = 0;
  virtual void predict(double dt) = 0;
  virtual void update(const Measurement& z) = 0;

  virtual Eigen::Vector2d position() const = 0;
  virtual Eigen::Vector2d velocity() const = 0;
  // Direction of motion as the model sees it; only its change between frames is used for the box.
  virtual double heading() const = 0;
  // Covariance of the predicted centre measurement (H P H^T + R, position rows): the Mahalanobis metric.
  virtual Eigen::Matrix2d position_innovation_covariance() const = 0;
};

class MotionModel {
 public:
  virtual ~MotionModel() = default;
  virtual std::unique_ptr<MotionFilter> start(const Measurement& first) const = 0;
};

// The velocity prior of a tracklet born without a velocity measurement (m/s).
inline constexpr double kUnmeasuredVelocityStd = 10.0;

}  // namespace scoretrack::tracking::kalman
