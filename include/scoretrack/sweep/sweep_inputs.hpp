#pragma once
// What a sweep loads once: the split's ground truth, the detections of its frames and the evaluation
// config. The frame order is the ground truth's (scenes in split order, samples along `next`), so the
// tracker output always covers exactly the samples the evaluation expects.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/eval/ground_truth.hpp"
#include "scoretrack/eval/gt_cache.hpp"
#include "scoretrack/sweep/config_evaluation.hpp"
#include "scoretrack/sweep/detection_store.hpp"

namespace scoretrack::sweep {

struct SweepInputRequest {
  std::filesystem::path detections;
  std::filesystem::path dataroot;
  std::string version = "v1.0-trainval";
  std::string split = "val";
  std::vector<std::string> scenes = {};  // instead of the split's scenes, when not empty (as eval --scenes)
  std::filesystem::path eval_config;     // empty = tracking_nips_2019
  std::filesystem::path camera;          // second source for configs with a fusion stage (optional)
  eval::GtCacheOptions gt_cache = {};
  // Called with the ground truth before the (much larger) detections are read, e.g. to check memory.
  std::function<void(const eval::GroundTruth&)> on_ground_truth = nullptr;
};

struct SweepInputs {
  eval::GroundTruth gt;
  std::vector<eval::GroundTruth> scene_gts;  // split_by_scene(gt)
  DetectionStore detections;
  std::vector<std::vector<fusion::SecondTracklet>> camera;  // per frame, when requested
  eval::EvalConfig eval_config = eval::default_eval_config();

  // Non-owning view for evaluate_config; the inputs must outlive it.
  SweepData data() const;
};

// Frames of the ground truth's samples: timestamp = microseconds x 1e-6, as io::frames_from_tables.
std::vector<io::Frame> frames_of(const eval::GroundTruth& gt);

SweepInputs load_sweep_inputs(const SweepInputRequest& request);

// The checks of loaded inputs before a sweep runs: detections of samples outside the split are an
// InputError unless `ignore_extra_samples` (then a warning), as is a split without any detection;
// frames without detections are a warning.
void check_sweep_inputs(const SweepInputs& inputs, const SweepInputRequest& request,
                        bool ignore_extra_samples);

}  // namespace scoretrack::sweep
