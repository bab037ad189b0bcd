#pragma once
// One sweep configuration end to end in memory: the tracker over the stored detections, its boxes
// straight into an eval::TrackingResults, then the nuScenes evaluation. No files are touched.
#include <map>
#include <string>
#include <vector>

#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/sweep/detection_store.hpp"
#include "scoretrack/tracking/track_runner.hpp"

namespace scoretrack::sweep {

// Everything a configuration is evaluated against; loaded once per sweep.
struct SweepData {
  const DetectionStore* detections = nullptr;
  const eval::GroundTruth* gt = nullptr;
  eval::EvalConfig eval_config = eval::default_eval_config();
  std::string meta_json = "{}";
};

struct ConfigEvaluation {
  eval::EvalResult result;
  tracking::TrackRunStats stats;
  double track_seconds = 0.0;
  double eval_seconds = 0.0;
};

// Runs the FrameLoop over every stored frame. Tracking ids are "<prefix><id>".
eval::TrackingResults track_in_memory(const DetectionStore& detections, const tracking::TrackerConfig& config,
                                      tracking::TrackRunStats* stats = nullptr,
                                      const std::string& id_prefix = "");

// Tracks each class with its own config (tracked and written classes reduced to that class; class gating
// makes this the same as that class's part of a full run) and merges the outputs per sample. Ids are
// prefixed by the class index so they stay distinct; a sample over `max_boxes_per_sample` keeps its
// highest scores, as the FrameLoop does.
eval::TrackingResults track_classes_separately(const DetectionStore& detections,
                                               const std::map<ObjectClass, tracking::TrackerConfig>& configs,
                                               std::size_t max_boxes_per_sample);

// validate_tracking_results + the evaluation; `results` is consumed so its memory is freed before the
// metric runs (eval::evaluate's two steps, done here one after the other). Single-threaded when
// eval_threads == 1, which sweeps use so that jobs do not oversubscribe the cores.
eval::EvalResult evaluate_results(const SweepData& data, eval::TrackingResults&& results,
                                  unsigned eval_threads);

ConfigEvaluation evaluate_config(const SweepData& data, const tracking::TrackerConfig& config,
                                 unsigned eval_threads = 1);

}  // namespace scoretrack::sweep
