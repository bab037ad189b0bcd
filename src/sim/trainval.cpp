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
  // Set from the table counts alone (no tracking result was looked at): the default world gives 24
  // annotations per instance against nuScenes' 18.1, so objects are annotated over 0.6 x the range
  // (36-48 m instead of 60-80 m), and 1.6 x as many objects bring the instances per scene (75.7) and
  // the annotations per sample (34.2) to those of v1.0-trainval.
  world.annotation_range_min *= 0.6;
  world.annotation_range_max *= 0.6;
  world.density *= 1.6;
  return world;
}

}  // namespace scoretrack::sim
