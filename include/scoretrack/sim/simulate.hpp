#pragma once
// `scoretrack simulate`: writes a synthetic nuScenes database (DIR/VERSION/*.json, the 13 tables the
// devkit loads, plus DIR/maps/*.png), CenterPoint-style detections (DIR/detections.json) and
// DIR/frames_meta.json, scene by scene so that memory stays bounded at any scale.
#include <cstdint>
#include <filesystem>
#include <string>

#include "scoretrack/sim/model_params.hpp"

namespace scoretrack::sim {

struct SimulateOptions {
  std::filesystem::path out_dir;
  std::size_t scenes = 10;
  std::uint64_t seed = 0;
  std::string version = "v1.0-trainval";
  std::string split = "val";  // an official split: scenes take its names, in list order
  std::size_t boxes_per_sample = 500;
  Difficulty difficulty = Difficulty::nuscenes;
  // The detector imitated (detector_profile.hpp): a profile, then a model file's overrides, if any.
  std::string detector = "centerpoint";
  std::filesystem::path detector_model;
  std::size_t samples_per_scene = 40;
  // Also write DIR/camera_tracks.json (a CenterTrack-like camera tracker, camera_tracker.hpp). Its random
  // streams are forks of their own: the other files are the same with or without it.
  bool camera_tracks = false;
  // The full v1.0-trainval database: the 700 train + 150 val scenes (in name order; `scenes`, if not 0,
  // takes the first ones), every sensor of the car with sweeps and ego poses, detections and frames
  // only for the val scenes. `split` is ignored.
  bool trainval = false;
};

struct SimulateSummary {
  std::size_t scenes = 0, samples = 0, instances = 0, annotations = 0, detections = 0, camera_boxes = 0;
  std::size_t detected_scenes = 0;  // scenes with detections (the val scenes with --trainval)
  std::uint64_t bytes_written = 0;
};

// Throws ConfigError for invalid options (unknown split, version not matching the split, too many scenes).
SimulateSummary simulate(const SimulateOptions& options);

}  // namespace scoretrack::sim
