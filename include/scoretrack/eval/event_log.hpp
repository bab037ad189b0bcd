#pragma once
// `eval --events FILE`: every event of the devkit's matching (MATCH, SWITCH, MISS, FP) per frame and
// class at the score threshold at which the devkit reports the class's MOTA, with positions, as the
// scene pictures draw them. The format is documented in docs/diagnostics.md.
#include <optional>
#include <string>
#include <vector>

#include "scoretrack/eval/center_distance.hpp"
#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/ground_truth.hpp"
#include "scoretrack/eval/scene_tracks.hpp"

namespace scoretrack::eval {

struct EventLogRequest {
  std::vector<std::string> scenes;  // scene names to write; empty = all
  MotmetricsCompat compat = MotmetricsCompat::v1_4;
  DistanceRounding rounding = DistanceRounding::openblas_avx2;
};

// `scenes` must come from build_scene_tracks(gt, ..., event_details = true) and `result` from
// evaluate_tracks on all of them. Returns the JSON text.
std::string event_log_json(const GroundTruth& gt, const std::vector<SceneTracks>& scenes,
                           const EvalResult& result, const EvalConfig& cfg, const EventLogRequest& request);

}  // namespace scoretrack::eval
