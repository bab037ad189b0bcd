#include "scoretrack/tracking/kalman/motion_model_registry.hpp"

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/tracking/kalman/constant_velocity.hpp"
#include "scoretrack/tracking/kalman/ctrv.hpp"

namespace scoretrack::tracking::kalman {
namespace {

using ModelFactory = std::unique_ptr<MotionModel> (*)(const MotionNoise&, bool);

template <typename Model>
std::unique_ptr<MotionModel> make(const MotionNoise& noise, bool use_velocity) {
  return std::make_unique<Model>(noise, use_velocity);
}

// The registry: a new motion model is one more row.
constexpr std::pair<std::string_view, ModelFactory> kModels[] = {
    {"cv", &make<ConstantVelocityModel>},
    {"ctrv", &make<CtrvModel>},
};

}  // namespace

std::unique_ptr<MotionModel> make_motion_model(std::string_view name, const MotionNoise& noise,
                                               bool use_velocity) {
  for (const auto& [n, factory] : kModels) {
    if (n == name) return factory(noise, use_velocity);
  }
  throw ConfigError(concat("unknown motion model \"", excerpt(name), "\""));
}

std::vector<std::string> motion_model_names() {
  std::vector<std::string> names;
  for (const auto& [n, unused] : kModels) names.emplace_back(n);
  return names;
}

}  // namespace scoretrack::tracking::kalman
