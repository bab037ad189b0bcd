#pragma once
// Detection pre-processing of the Kalman tracker: tracked classes only, the per-class score floor, and
// per-class BEV non-maximum suppression of duplicates.
#include <span>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/tracking/kalman/kalman_config.hpp"

namespace scoretrack::tracking::kalman {

// The detections that survive, by descending score (stable: input order on ties). A detection is
// suppressed when its BEV IoU with a kept detection of its class that scores at least as high exceeds the
// class's nms_iou (1 disables it).
std::vector<Box> preprocess(std::span<const Box> detections, const KalmanConfig& config, ClassSet tracked);

}  // namespace scoretrack::tracking::kalman
