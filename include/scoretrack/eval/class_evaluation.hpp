#pragma once
// The devkit's TrackingEvaluation for one class: score thresholds from the recall targets, one MOT
// matching run per distinct threshold, and the num_thresholds-entry metric arrays.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "scoretrack/eval/center_distance.hpp"
#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/eval/mot_accumulator.hpp"
#include "scoretrack/eval/scene_tracks.hpp"

namespace scoretrack::eval {

// TrackingMetricData: per-threshold arrays (array order: entry 0 = recall target 1.0). The amota and
// amotp slots of `metrics` stay empty.
struct ClassMetricData {
  std::vector<double> confidence;
  std::vector<double> recall_hypo;
  std::array<std::vector<double>, kNumMetrics> metrics;
  // numpy's dtype of each array in the devkit: integer counts stay int64 unless NaN padding made them
  // float; metrics_details.json then writes 4, not 4.0.
  std::array<bool, kNumMetrics> integral{};
  const std::vector<double>& operator[](Metric m) const { return metrics[metric_index(m)]; }
};

// The per-threshold metrics of one matching run, by Metric index (amota/amotp unused).
using ThresholdMetrics = std::array<double, kNumMetrics>;

class ClassEvaluation {
 public:
  ClassEvaluation(const std::vector<SceneTracks>& scenes, ObjectClass cls, const EvalConfig& cfg,
                  MotmetricsCompat compat, DistanceRounding rounding = DistanceRounding::openblas_avx2);

  std::size_t gt_box_count() const { return gt_box_count_; }
  std::size_t gt_track_count() const { return gt_track_count_; }

  // The unthresholded run: collects the scores of MATCHed predictions and derives thresholds and
  // recall targets (both in array order). Must run before distinct_thresholds().
  void compute_thresholds();
  const std::vector<double>& thresholds() const { return thresholds_; }
  const std::vector<double>& recall_targets() const { return recall_hypo_; }
  const std::vector<double>& tp_scores() const { return tp_scores_; }
  // Non-NaN thresholds in array order without repeats: the runs the devkit evaluates.
  std::vector<double> distinct_thresholds() const;

  // One matching run keeping predictions with score >= threshold (all, if nullopt). Thread-safe.
  ThresholdMetrics run(std::optional<double> threshold, std::vector<double>* tp_scores = nullptr) const;

  // The metric arrays from the runs of distinct_thresholds() (same order).
  ClassMetricData assemble(const std::vector<ThresholdMetrics>& runs) const;

 private:
  // The class's boxes of all frames in flat arrays, frame after frame: each run streams through
  // them in order (a vector per frame and field scattered them over the heap, and the runs waited on
  // memory). A frame is its ranges in those arrays.
  struct GtPoint {
    double x, y, gg;  // gg: the squared norm, as scikit-learn precomputes it
  };
  struct PredPoint {
    double x, y, pp, score;
  };
  struct Frame {
    std::uint32_t gt_begin, gt_count, pred_begin, pred_count;
  };
  struct Scene {
    std::uint32_t num_gt_ids = 0;
    std::vector<Frame> frames;
  };
  std::vector<std::uint32_t> gt_ids_, pred_ids_;
  std::vector<GtPoint> gt_;
  std::vector<PredPoint> pred_;
  std::vector<Scene> scenes_;
  const EvalConfig* cfg_;
  MotmetricsCompat compat_;
  DistanceRounding rounding_;
  std::size_t gt_box_count_ = 0;
  std::size_t gt_track_count_ = 0;
  std::vector<double> thresholds_, recall_hypo_, tp_scores_;
};

}  // namespace scoretrack::eval
