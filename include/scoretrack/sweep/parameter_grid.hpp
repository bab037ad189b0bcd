#pragma once
// The configurations of a sweep: a base tracker config and a list of axes (parameter name, values as
// text); every configuration is one point of their cartesian product, the last axis varying fastest.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::sweep {

struct GridAxis {
  std::string name;                 // canonical tracker parameter name (set_parameter)
  std::vector<std::string> values;  // textual values, as set_parameter takes them
};

// The tracker parameter a grid name refers to: the short aliases activation, deletion and detection
// stand for the *_threshold parameters; other names pass through unchanged.
std::string canonical_parameter(std::string_view name);

// "NAME=START:STOP:STEP" (inclusive of STOP up to rounding, STEP > 0, START <= STOP) or
// "NAME=V1,V2,...". Throws ConfigError naming `source` for a missing '=', an empty or malformed range,
// a non-positive step or an empty value. Parameter names are checked by validate_grid.
GridAxis parse_axis(std::string_view spec, const std::string& source = "--grid");

// The values of an inclusive range, printed with at most 12 significant digits so that 0.1 + 2 * 0.05
// reads 0.2. Integer endpoints and step give integers.
std::vector<std::string> range_values(std::string_view start, std::string_view stop, std::string_view step,
                                      const std::string& source);

// A grid file: {"decay": "0:0.4:0.05", "score_update": ["mul", "max"], "activation": [0, 0.1]}
// (a string is a range or a comma list, an array lists values; null stands for "none"). Keys keep
// the file's order.
std::vector<GridAxis> axes_from_json(const nlohmann::ordered_json& j, const std::string& source);
// A grid file, or else a grid preset name ("sweep-example").
std::vector<GridAxis> load_grid_file(const std::filesystem::path& name_or_path);

class ParameterGrid {
 public:
  ParameterGrid() = default;
  ParameterGrid(tracking::TrackerConfig base, std::vector<GridAxis> axes);

  const tracking::TrackerConfig& base() const { return base_; }
  const std::vector<GridAxis>& axes() const { return axes_; }
  // Number of configurations; 1 for an empty grid (the base config alone).
  std::uint64_t size() const { return size_; }

  // The value index of every axis for configuration `index` (last axis fastest).
  std::vector<std::size_t> coordinates(std::uint64_t index) const;
  // (name, value) of every axis for configuration `index`.
  std::vector<std::pair<std::string, std::string>> parameters(std::uint64_t index) const;
  // The base config with configuration `index`'s values applied and validated.
  tracking::TrackerConfig config(std::uint64_t index) const;

 private:
  tracking::TrackerConfig base_;
  std::vector<GridAxis> axes_;
  std::uint64_t size_ = 1;
};

// All checks before any work starts: duplicate axes, empty axes, unknown parameter names and values the
// tracker rejects (each value applied to the base config), a product above `max_configs`, and any
// combination of the lifecycle, decay, score_update and score_model axes that validate refuses (decay
// with the count lifecycle): a grid with one such point is refused as a whole. Throws ConfigError.
ParameterGrid make_grid(tracking::TrackerConfig base, std::vector<GridAxis> axes, std::uint64_t max_configs);

// "--shard i/N" (0 <= i < N): configuration k belongs to shard k mod N.
struct Shard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
  bool contains(std::uint64_t config_index) const { return config_index % count == index; }
};
Shard parse_shard(std::string_view text);

}  // namespace scoretrack::sweep
