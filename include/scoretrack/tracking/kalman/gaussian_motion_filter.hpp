#pragma once
// What the filters of the motion models share: a Gaussian state with the centre (x, y) first, the noise,
// the velocity switch, and the model that starts a filter from its first measurement. A motion model is
// then its filter's initial_state, predict and update, and one row of the registry in
// motion_model_registry.cpp.
#include <memory>
#include <utility>

#include "scoretrack/tracking/kalman/kalman_filter.hpp"
#include "scoretrack/tracking/kalman/motion_model.hpp"

namespace scoretrack::tracking::kalman {

// Derived is the filter itself (for clone()), N the size of its state.
template <class Derived, int N>
class GaussianMotionFilter : public MotionFilter {
 public:
  using State = Gaussian<N>;
  GaussianMotionFilter(State state, MotionNoise noise, bool use_velocity)
      : state_(std::move(state)), noise_(noise), use_velocity_(use_velocity) {}

  std::unique_ptr<MotionFilter> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
  Eigen::Vector2d position() const override { return state_.mean.template head<2>(); }
  const State& state() const { return state_; }

 protected:
  State state_;
  MotionNoise noise_;
  bool use_velocity_;
};

// The model of a filter type: starts Filter at Filter::initial_state of the first measurement.
template <class Filter>
class FilterMotionModel final : public MotionModel {
 public:
  FilterMotionModel(MotionNoise noise, bool use_velocity) : noise_(noise), use_velocity_(use_velocity) {}
  std::unique_ptr<MotionFilter> start(const Measurement& first) const override {
    return std::make_unique<Filter>(Filter::initial_state(first, noise_, use_velocity_), noise_,
                                    use_velocity_);
  }

 private:
  MotionNoise noise_;
  bool use_velocity_;
};

}  // namespace scoretrack::tracking::kalman
