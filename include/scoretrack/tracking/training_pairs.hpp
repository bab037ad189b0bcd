#pragma once
// CBMOT's training pairs for the learned score update (tracker.py tain_data, main.py --Lidar_traindata):
// each frame's matched detections are matched greedily to the ground truth (per ground-truth box in
// order, the nearest unmatched detection of its class within its class's gate, float64 distances from the
// float32 back-projected centres); a matched detection gives ([tracklet score, detection score], 1.0),
// the others ([...], 0.0), true positives first.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/eval/cbmot_ground_truth.hpp"
#include "scoretrack/tracking/score_training.hpp"
#include "scoretrack/tracking/tracker.hpp"

namespace scoretrack::tracking {

// Appends one frame's pairs; `gates` are the tracker's max_distance (CBMOT's velocity_error table, used
// as float32).
void append_training_pairs(std::span<const MatchRecord> matches, std::span<const eval::CbmotGtBox> truth,
                           const std::array<double, kNumDetectionClasses>& gates,
                           std::vector<TrainingPair>& out);

// The file as main.py's json.dump writes it: {"data": [[[0.5, 0.25], 1.0], ...]}, floats in repr() form.
std::string training_pairs_json(const std::vector<TrainingPair>& pairs);

}  // namespace scoretrack::tracking
