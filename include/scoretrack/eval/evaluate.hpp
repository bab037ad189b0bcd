#pragma once
// The nuScenes tracking evaluation (devkit TrackingEval.evaluate) as a pure function of in-memory
// ground truth and results, so that a sweep can call it many times with GT loaded once.
#include <array>
#include <string>
#include <vector>

#include "scoretrack/eval/class_evaluation.hpp"
#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/eval/ground_truth.hpp"
#include "scoretrack/eval/mot_accumulator.hpp"
#include "scoretrack/eval/scene_tracks.hpp"
#include "scoretrack/eval/tracking_results.hpp"

namespace scoretrack::eval {

struct EvalOptions {
  unsigned threads = 0;  // 0 = std::thread::hardware_concurrency(); results do not depend on it
  MotmetricsCompat compat = MotmetricsCompat::v1_4;
  // Whose rounding of scikit-learn's centre distance to reproduce (README, "Centre distances").
  DistanceRounding distance_rounding = DistanceRounding::openblas_avx2;
};

struct EvalResult {
  // By tracking-class index (alphabetical = ObjectClass order).
  std::array<ClassMetricData, kNumTrackingClasses> details;
  // label_metrics[metric][class]; NaN where undefined.
  std::array<std::array<double, kNumTrackingClasses>, kNumMetrics> label_metrics{};
  // Over classes: nansum for mt, ml, tp, fp, fn, ids, frag; nanmean otherwise.
  std::array<double, kNumMetrics> aggregated{};
  double eval_time = 0.0;  // seconds of metric computation (as the devkit's eval_time)
  nlohmann::ordered_json cfg;
  std::string meta_json = "{}";

  double label(Metric m, ObjectClass c) const { return label_metrics[metric_index(m)][class_index(c)]; }
  double overall(Metric m) const { return aggregated[metric_index(m)]; }
};

// Validates nothing: `results` must have passed validate_tracking_results for `gt`.
EvalResult evaluate(const GroundTruth& gt, const TrackingResults& results, const EvalConfig& cfg,
                    const EvalOptions& options = {});

// The same on already built tracks (e.g. one scene of build_scene_tracks for per-scene metrics).
EvalResult evaluate_tracks(const std::vector<SceneTracks>& scenes, const EvalConfig& cfg,
                           const EvalOptions& options = {});

}  // namespace scoretrack::eval
