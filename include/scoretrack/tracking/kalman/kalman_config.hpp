#pragma once
// The parameters of the Kalman tracker ("tracker": "kalman"), the "kalman" object of a tracker config.
// The lifecycle (score update, decay, thresholds, max_age, min_hits) is the shared TrackerConfig's.
#include <array>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/tracking/kalman/motion_model.hpp"

namespace scoretrack::tracking::kalman {

struct ClassParams {
  std::string motion = "cv";    // motion model name (motion_model_registry.hpp)
  std::string cost = "centre";  // association cost name (association_cost.hpp)
  double gate = 2.0;            // a pair is allowed when cost <= gate (the cost's own unit)
  double search_radius = 5.0;   // m: pairs whose centres are farther apart are never scored
  double score_floor = 0.0;     // detections scoring below it are dropped
  double nms_iou = 1.0;     // a detection overlapping a higher-scoring one by BEV IoU > nms_iou is dropped
  double high_score = 0.0;  // two-stage split: detections scoring >= it are associated first
  MotionNoise noise;
};

// Per-class defaults: CBMOT's tuned centre gates, CTRV for vehicles, constant velocity for the rest.
std::array<ClassParams, kNumDetectionClasses> default_class_params();

struct KalmanConfig {
  std::string solver = "hungarian";  // assignment solver name (assignment_solver.hpp)
  bool two_stage = true;             // confident detections first, then the rest against what is left
  bool low_births = false;           // whether unmatched second-stage detections start tracklets
  bool use_velocity = true;          // the detector's velocity is a measurement
  bool filtered_output = true;       // matched tracklets are written at the filtered centre
  std::array<ClassParams, kNumDetectionClasses> classes = default_class_params();
};

// Overlays the keys of `j` (the "kalman" object) onto `base`. Per-class keys take a value for every class
// or an object {class: value}. Throws ConfigError naming `source` and "kalman.KEY[.CLASS]".
KalmanConfig apply_kalman_json(KalmanConfig base, const nlohmann::json& j, const std::string& source);
// Per-class keys list the classes in `classes` only.
nlohmann::json to_json(const KalmanConfig& config, ClassSet classes);
// Throws ConfigError("invalid tracker config: ...") for a value out of range.
void validate(const KalmanConfig& config);

}  // namespace scoretrack::tracking::kalman
