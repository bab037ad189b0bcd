#include "scoretrack/persist/second_chance_gate.hpp"

#include "scoretrack/persist/box_overlap_3d.hpp"

namespace scoretrack::persist {

std::optional<std::uint32_t> second_chance_match(const OisConfig& config, const WorldBox& detection,
                                                 const std::vector<GateCandidate>& candidates) {
  std::optional<std::uint32_t> best;
  double best_value = 0.0;
  const WorldBox det = with_min_extent(detection, config.overlap_min_extent);
  for (const GateCandidate& candidate : candidates) {
    const WorldBox box = with_min_extent(candidate.box, config.overlap_min_extent);
    const std::uint32_t id = candidate.id;
    switch (config.gate_3d) {
      case Gate3d::off:
        return std::nullopt;
      case Gate3d::iou: {
        const double v = iou_3d(det, box);
        if (v > config.gate_3d_min_iou && (!best || v > best_value)) best = id, best_value = v;
        break;
      }
      case Gate3d::centre_distance: {
        const double v = relative_centre_distance(det, box);
        if (v < config.gate_3d_max_distance && (!best || v < best_value)) best = id, best_value = v;
        break;
      }
    }
  }
  return best;
}

}  // namespace scoretrack::persist
