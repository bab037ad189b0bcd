#pragma once
// `eval --extra-metrics`: TrackEval's HOTA and Identity metrics on the boxes of the devkit's pass (after
// filters, track-mean scores and interpolation), per class at the score threshold at which the devkit
// reports the class's MOTA, each scene a sequence.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scoretrack/eval/center_distance.hpp"
#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/hota.hpp"
#include "scoretrack/eval/identity.hpp"
#include "scoretrack/eval/scene_tracks.hpp"

namespace scoretrack::eval {

struct ExtraClassMetrics {
  bool evaluated = false;           // false: no GT (the devkit's NaN class); the figures below are unset
  std::optional<double> threshold;  // predictions kept with score >= threshold; none = all of them
  HotaResult hota;
  IdentityResult identity;
};

struct ExtraSceneMetrics {
  std::string name;
  std::array<ExtraClassMetrics, kNumTrackingClasses> classes;  // evaluated = the scene has GT of the class
  HotaResult hota_mean;
  IdentityResult identity_mean;
};

struct ExtraMetrics {
  std::array<ExtraClassMetrics, kNumTrackingClasses> classes;
  // TrackEval's class-averaged combination over the evaluated classes.
  HotaResult hota_mean;
  IdentityResult identity_mean;
  std::vector<ExtraSceneMetrics> scenes;  // filled when requested
};

// The threshold of the devkit's label metrics for a class: the confidence at the first maximal MOTA
// entry. nullopt when it is NaN (no recall target reached: every prediction counts, as in the devkit's
// unthresholded pass). Throws Error for a class without GT (all MOTA NaN).
std::optional<double> mota_threshold(const ClassMetricData& md);

// The TrackEval sequence of one scene and class: GT boxes of the class and predictions with score >=
// threshold, similarity max(0, 1 - d / dist_th_tp) with d the devkit's centre distance.
Sequence build_sequence(const SceneTracks& scene, ObjectClass cls, std::optional<double> threshold,
                        double dist_th_tp, DistanceRounding rounding = DistanceRounding::openblas_avx2);

// `result` is the devkit evaluation of `scenes`. Scenes and classes run on `threads` threads.
ExtraMetrics compute_extra_metrics(const std::vector<SceneTracks>& scenes, const EvalResult& result,
                                   const EvalConfig& cfg, bool per_scene, unsigned threads = 0,
                                   DistanceRounding rounding = DistanceRounding::openblas_avx2);

}  // namespace scoretrack::eval
