#pragma once
// The motion models by name: the registry that knows every model (motion_model_registry.cpp), above the
// models it lists and the interfaces they implement (motion_model.hpp).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "scoretrack/tracking/kalman/motion_model.hpp"

namespace scoretrack::tracking::kalman {

// `use_velocity`: the detector's velocity is a measurement (and the birth velocity); otherwise only the
// centre (and heading) are measured and a tracklet is born at rest with a wide velocity prior.
std::unique_ptr<MotionModel> make_motion_model(std::string_view name, const MotionNoise& noise,
                                               bool use_velocity);
// Names make_motion_model accepts.
std::vector<std::string> motion_model_names();

}  // namespace scoretrack::tracking::kalman
