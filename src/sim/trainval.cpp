#include "trainval.hpp"

#include <algorithm>

#include "scoretrack/io/splits.hpp"

namespace scoretrack::sim {

std::vector<std::string> trainval_scenes() {
  auto names = *io::official_split_scenes("train");
  const auto val = *io::official_split_scenes("val");
  names.insert(names.end(), val.begin(), val.end());
  std::sort(names.begin(), names.end());
  return names;
}

WorldParams trainval_world(WorldParams world) {
  // Set from the table counts alone (no tracking result was looked at). The annotation range sets the
  // annotations per instance (nuScenes 18.1; the default world's 60-80 m give 26.5), the density then the
  // instances per scene (75.7); both were solved for the mean over seeds 1-20 of the 850 trainval
  // scenes (docs/trainval.md).
  world.annotation_range_min *= 0.545;
  world.annotation_range_max *= 0.545;
  world.density *= 1.75;
  return world;
}

ScenesPerLog trainval_scenes_per_log() {
  return {8, 17};
}

}  // namespace scoretrack::sim
