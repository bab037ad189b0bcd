#pragma once
// The gate_3d option: a detection that fails the 2-D IoU gate gets a second chance in 3-D. Its world box
// (centroid and extent) is compared with the boxes of the candidates that were visible in the image; the
// best one that passes the 3-D test is the same object. It catches the paper's failure at close range, where
// a stored box a few centimetres off reprojects with a 2-D IoU under the gate.
#include <cstdint>
#include <optional>
#include <vector>

#include "scoretrack/persist/camera.hpp"
#include "scoretrack/persist/ois_config.hpp"

namespace scoretrack::persist {

struct GateCandidate {
  std::uint32_t id = 0;
  WorldBox box;
};

// candidates: nearest first. The one with the highest 3-D IoU above gate_3d_min_iou (gate_3d = iou) or the
// smallest relative centre distance below gate_3d_max_distance (centre_distance); the nearer on ties.
// nullopt when gate_3d is off or none passes.
std::optional<std::uint32_t> second_chance_match(const OisConfig& config, const WorldBox& detection,
                                                 const std::vector<GateCandidate>& candidates);

}  // namespace scoretrack::persist
