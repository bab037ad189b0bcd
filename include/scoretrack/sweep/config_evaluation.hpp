#pragma once
#include "scoretrack/fusion/fusion_frame.hpp"
// One sweep configuration end to end in memory: the tracker over the stored detections, its boxes
// straight into an eval::TrackingResults, then the nuScenes evaluation. No files are touched.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/extra_metrics.hpp"
#include "scoretrack/sweep/detection_store.hpp"
#include "scoretrack/tracking/track_runner.hpp"

namespace scoretrack::sweep {

// Everything a configuration is evaluated against; loaded once per sweep.
struct SweepData {
  const DetectionStore* detections = nullptr;  // frames in the order of gt's scenes and samples
  const eval::GroundTruth* gt = nullptr;
  // gt split into one GroundTruth per scene (split_by_scene), so that a configuration can be tracked
  // and turned into SceneTracks scene by scene: only one scene's tracker output is alive at a time.
  const std::vector<eval::GroundTruth>* scene_gts = nullptr;
  eval::EvalConfig eval_config = eval::default_eval_config();
  std::string meta_json = "{}";
  // The second source of a config's fusion stage (sweep --fuse), per frame in detections' order.
  const std::vector<std::vector<fusion::SecondTracklet>>* camera = nullptr;
  // Also compute eval --extra-metrics' HOTA and Identity (sweep --metric hota, --extra-metrics) on the
  // same tracks; off by default, when nothing beyond the devkit's pass runs.
  bool extra_metrics = false;
};

// The metrics of one evaluated configuration.
struct Evaluation {
  eval::EvalResult result;
  std::optional<eval::ExtraMetrics> extra;  // when SweepData::extra_metrics
};

struct ConfigEvaluation {
  eval::EvalResult result;
  std::optional<eval::ExtraMetrics> extra;  // when SweepData::extra_metrics
  tracking::TrackRunStats stats;
  double track_seconds = 0.0;  // wall clock
  double eval_seconds = 0.0;
  double track_cpu_seconds = 0.0;  // CPU time of the calling thread (meaningful with eval_threads == 1)
  double eval_cpu_seconds = 0.0;
};

// Runs the FrameLoop over every stored frame. Tracking ids are "<prefix><id>".
eval::TrackingResults track_in_memory(const DetectionStore& detections, const tracking::TrackerConfig& config,
                                      tracking::TrackRunStats* stats = nullptr,
                                      const std::string& id_prefix = "");

// validate_tracking_results + the evaluation; `results` is consumed so its memory is freed before the
// metric runs (eval::evaluate's two steps, done here one after the other). Single-threaded when
// eval_threads == 1, which sweeps use so that jobs do not oversubscribe the cores.
Evaluation evaluate_results(const SweepData& data, eval::TrackingResults&& results, unsigned eval_threads);

// One GroundTruth per scene of `gt` (same split name and custom flag).
std::vector<eval::GroundTruth> split_by_scene(const eval::GroundTruth& gt);

// Tracks scene by scene, building each scene's SceneTracks (eval::build_scene_tracks on that scene) as
// soon as its frames are tracked, then runs the metrics (eval::evaluate_tracks). Equal to
// evaluate_results(track_in_memory(...)) since the devkit's track building is per scene; needs
// data.scene_gts. The submission checks run per scene (the "no box at all" check on the whole).
ConfigEvaluation evaluate_config(const SweepData& data, const tracking::TrackerConfig& config,
                                 unsigned eval_threads = 1);

}  // namespace scoretrack::sweep
