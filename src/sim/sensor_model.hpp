#pragma once
// What the sensors and annotators see of a scene: annotation range, occlusion by other objects and by
// unannotated structure, lidar and radar point counts, camera visibility bins.
#include "scoretrack/sim/model_params.hpp"
#include "scoretrack/sim/random.hpp"
#include "scoretrack/sim/world.hpp"

namespace scoretrack::sim {

// Fills annotated, distance, visible_fraction, lidar_pts, radar_pts and visibility of every agent frame and
// adds the annotation jitter to the centres.
void observe_scene(const WorldParams& params, SceneWorld& world, Rng rng);

}  // namespace scoretrack::sim
