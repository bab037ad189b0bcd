#pragma once
// Parameters of the Object Integrity Score and of the association (configs/ois.json). The defaults are the
// paper's rule; the association options below them are extensions (docs/persist.md), each off by default.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace scoretrack::persist {

// A second chance for a detection that fails the 2-D IoU gate: its world box against the candidates'.
enum class Gate3d {
  off,              // the paper: the 2-D IoU alone decides
  iou,              // same object when the 3-D IoU of the world boxes is above gate_3d_min_iou
  centre_distance,  // same object when the centre distance relative to the extents is below
                    // gate_3d_max_distance
};

// Where a stored object's box comes from.
enum class PositionUpdate {
  best_observation,  // the paper: the box of the observation with the highest S_obj
  weighted_mean,     // the S_obj-weighted mean centre and extent of every associated observation
};

struct OisConfig {
  double d_min = 0.8;           // closest reliable depth (m): S_depth is 0 at and below it
  double d_max = 3.0;           // farthest reliable depth (m): S_depth is 1 at and beyond it
  double poc_weight = 0.4;      // a in S_obj = a S_poc + (1 - a) S_depth
  std::size_t k_nearest = 5;    // stored objects considered per detection
  double iou_threshold = 0.7;   // same object when the 2-D IoU is strictly above this
  double near_plane = 0.05;     // m; box parts closer to the camera plane are clipped before projection
  double grid_cell_size = 1.0;  // m; cell edge of the spatial hash grid (speed only, never results)
  // Association options (extensions of the paper's rule):
  Gate3d gate_3d = Gate3d::off;
  double gate_3d_min_iou = 0.2;       // for gate_3d = iou: strictly above
  double gate_3d_max_distance = 0.5;  // for gate_3d = centre_distance: strictly below
  PositionUpdate position_update = PositionUpdate::best_observation;
  bool merge_overlapping = false;   // merge two stored objects whose boxes come to overlap
  double merge_min_iou = 0.3;       // 3-D IoU strictly above which they are merged
  double overlap_min_extent = 0.0;  // m; gate_3d and merging take every box edge as at least this long
};

const char* to_string(Gate3d gate);
const char* to_string(PositionUpdate update);
std::optional<Gate3d> parse_gate_3d(std::string_view name);
std::optional<PositionUpdate> parse_position_update(std::string_view name);

// Throws ConfigError for a value out of range (the message names the key).
void validate(const OisConfig& config);

// Reads a JSON object whose keys are a subset of OisConfig's fields (plus "preset": a built-in preset the
// other keys change, and "description": ignored); missing keys keep their defaults (or the preset's),
// unknown keys and wrongly typed or out-of-range values are ConfigErrors naming the file and key.
OisConfig load_ois_config(const std::filesystem::path& path);
// A config's JSON text; `source` names it in messages (a path, "preset NAME").
OisConfig parse_ois_config(std::string_view text, const std::string& source);

// The built-in presets: "ois" (the paper's rule, configs/ois.json) and "ois-clean" (configs/ois-clean.json).
std::optional<OisConfig> ois_preset(std::string_view name);

// A config file path, or else a preset name: what `persist --config` accepts (core/presets.hpp).
OisConfig load_ois_config_or_preset(const std::string& name_or_path);

// The effective configuration as a JSON object (same keys as the file).
std::string ois_config_json(const OisConfig& config);

}  // namespace scoretrack::persist
