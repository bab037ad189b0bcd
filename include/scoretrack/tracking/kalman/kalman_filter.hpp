#pragma once
// The (extended) Kalman filter equations on fixed-size Eigen types, shared by every motion model: a model
// supplies the propagated mean, its Jacobian and noise; these functions do the covariance algebra.
#include <Eigen/Core>
#include <Eigen/LU>

namespace scoretrack::tracking::kalman {

template <int N>
struct Gaussian {
  Eigen::Matrix<double, N, 1> mean;
  Eigen::Matrix<double, N, N> cov;
};

// Prediction: the mean already propagated through the motion function f, F its Jacobian, Q the process
// noise of the step. P' = F P F^T + Q.
template <int N>
Gaussian<N> predicted(const Eigen::Matrix<double, N, 1>& propagated_mean,
                      const Eigen::Matrix<double, N, N>& cov, const Eigen::Matrix<double, N, N>& F,
                      const Eigen::Matrix<double, N, N>& Q) {
  return {propagated_mean, F * cov * F.transpose() + Q};
}

// Measurement update with innovation y = z - h(x), H the Jacobian of h, R the measurement noise.
// Joseph form, so the covariance stays symmetric positive definite in floating point.
template <int N, int M>
Gaussian<N> updated(const Gaussian<N>& prior, const Eigen::Matrix<double, M, 1>& innovation,
                    const Eigen::Matrix<double, M, N>& H, const Eigen::Matrix<double, M, M>& R) {
  const Eigen::Matrix<double, M, M> S = H * prior.cov * H.transpose() + R;
  const Eigen::Matrix<double, N, M> K = prior.cov * H.transpose() * S.inverse();
  const Eigen::Matrix<double, N, N> I_KH = Eigen::Matrix<double, N, N>::Identity() - K * H;
  return {prior.mean + K * innovation, I_KH * prior.cov * I_KH.transpose() + K * R * K.transpose()};
}

}  // namespace scoretrack::tracking::kalman
