#pragma once
// Parameters of the Object Integrity Score and of the association (configs/ois.json).
#include <cstddef>
#include <filesystem>
#include <string>

namespace scoretrack::persist {

struct OisConfig {
  double d_min = 0.8;           // closest reliable depth (m): S_depth is 0 at and below it
  double d_max = 3.0;           // farthest reliable depth (m): S_depth is 1 at and beyond it
  double poc_weight = 0.4;      // a in S_obj = a S_poc + (1 - a) S_depth
  std::size_t k_nearest = 5;    // stored objects considered per detection
  double iou_threshold = 0.7;   // same object when the 2-D IoU is strictly above this
  double near_plane = 0.05;     // m; box parts closer to the camera plane are clipped before projection
  double grid_cell_size = 1.0;  // m; cell edge of the spatial hash grid (speed only, never results)
};

// Throws ConfigError for a value out of range (the message names the key).
void validate(const OisConfig& config);

// Reads a JSON object whose keys are a subset of OisConfig's fields; missing keys keep their defaults,
// unknown keys and wrongly typed or out-of-range values are ConfigErrors naming the file and key.
OisConfig load_ois_config(const std::filesystem::path& path);

// The effective configuration as a JSON object (same keys as the file).
std::string ois_config_json(const OisConfig& config);

}  // namespace scoretrack::persist
