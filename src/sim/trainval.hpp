#pragma once
// What `simulate --trainval` changes: the scene list (the official train and val splits), the world's
// object counts and the scenes per log, set so that the tables have the record counts of the real
// v1.0-trainval.
#include <cstddef>
#include <string>
#include <vector>

#include "scoretrack/sim/model_params.hpp"

namespace scoretrack::sim {

// The 850 scene names of train and val, in name order (as the real scene table).
std::vector<std::string> trainval_scenes();

// nuScenes v1.0-trainval has 75.7 instances per scene and 18.1 annotations per instance; scenes of the
// default world have fewer, longer-lived objects. This world has more objects and a shorter annotation
// range, so that instance and annotation counts match the real tables (docs/trainval.md).
WorldParams trainval_world(WorldParams world);

// How many consecutive scenes one log (drive) holds: uniform in [min, max].
struct ScenesPerLog {
  std::size_t min = 1, max = 6;
};

// nuScenes v1.0-trainval has 850 scenes in 68 logs, 12.5 per log on average.
ScenesPerLog trainval_scenes_per_log();

}  // namespace scoretrack::sim
