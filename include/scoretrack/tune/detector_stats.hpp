#pragma once
// What `tune` measures of a detector against the ground truth, with the evaluation's matching (same
// class, centre distance <= 2 m, detections taken by descending score, each the nearest free GT box):
// per tracking class the centre and velocity errors of the true positives (overall and by range), recall
// by range, precision by score, the duplicate rate and how often the velocity is exactly zero.
#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/eval/ground_truth.hpp"
#include "scoretrack/sweep/detection_store.hpp"

namespace scoretrack::tune {

inline constexpr double kMatchDistance = 2.0;  // m, the devkit's dist_th_tp
inline constexpr double kRangeBin = 10.0;      // m
inline constexpr std::size_t kRangeBins = 6;   // 0-10, ..., 50-60 m and beyond in the last
inline constexpr std::size_t kScoreBins = 10;  // 0.0-0.1, ..., 0.9-1.0

struct ErrorMoments {
  std::size_t n = 0;
  double sum_x = 0, sum_y = 0, sum_xx = 0, sum_yy = 0;
  void add(double ex, double ey);
  double bias_x() const { return n ? sum_x / n : 0.0; }
  double bias_y() const { return n ? sum_y / n : 0.0; }
  // The per-axis spread about zero, sqrt(E[(ex^2 + ey^2) / 2]): what a Kalman filter's measurement
  // noise sigma stands for (bias included).
  double sigma() const;
};

struct RangeBinStats {
  std::size_t gt = 0, matched_gt = 0;
  ErrorMoments position, velocity;
  double recall() const { return gt ? static_cast<double>(matched_gt) / gt : 0.0; }
};

struct ScoreBinStats {
  std::size_t detections = 0, true_positives = 0;
  double precision() const { return detections ? static_cast<double>(true_positives) / detections : 0.0; }
};

struct ClassStats {
  std::size_t gt = 0, detections = 0, true_positives = 0, duplicates = 0, zero_velocity = 0;
  ErrorMoments position;  // detection centre - GT centre (x, y), metres
  ErrorMoments velocity;  // detection velocity - GT velocity (from the GT track), m/s; GT with a velocity
  std::array<RangeBinStats, kRangeBins> by_range{};  // by the GT box's distance to the ego
  std::array<ScoreBinStats, kScoreBins> by_score{};
  double recall() const { return gt ? static_cast<double>(true_positives) / gt : 0.0; }
  double duplicate_rate() const { return detections ? static_cast<double>(duplicates) / detections : 0.0; }
  double zero_velocity_rate() const {
    return detections ? static_cast<double>(zero_velocity) / detections : 0.0;
  }
};

struct DetectorStats {
  std::size_t samples = 0;
  std::array<ClassStats, kNumTrackingClasses> classes{};
};

// `detections` frames must be gt's samples in order (sweep::load_sweep_inputs builds them so).
DetectorStats measure_detector(const sweep::DetectionStore& detections, const eval::GroundTruth& gt);

// GT velocities as the devkit derives them: the centre difference of the instance's previous and next
// annotations over their time difference (one side at the ends); nullopt for an instance seen once.
std::vector<std::vector<std::optional<Vec2>>> gt_velocities(const eval::GtScene& scene);

nlohmann::ordered_json to_json(const DetectorStats& stats);

}  // namespace scoretrack::tune
