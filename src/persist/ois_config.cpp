#include "scoretrack/persist/ois_config.hpp"

#include <spdlog/spdlog.h>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/input_file.hpp"
#include "scoretrack/core/presets.hpp"
#include "scoretrack/io/json_parse.hpp"
#include "scoretrack/io/json_writer.hpp"

namespace scoretrack::persist {
namespace {

void require(bool ok, const std::string& where, const std::string& key, const std::string& what) {
  if (!ok) throw ConfigError(where + "key '" + excerpt(key) + "': " + what);
}

double read_number(const nlohmann::json& value, const std::string& where, const std::string& key) {
  require(value.is_number(), where, key, "must be a number");
  const double v = value.get<double>();
  require(std::isfinite(v), where, key, "must be finite");
  return v;
}

std::string read_string(const nlohmann::json& value, const std::string& where, const std::string& key) {
  require(value.is_string(), where, key, "must be a string");
  return value.get<std::string>();
}

constexpr const char* kKnownKeys =
    "d_min, d_max, poc_weight, k_nearest, iou_threshold, near_plane, grid_cell_size, gate_3d, "
    "gate_3d_min_iou, gate_3d_max_distance, position_update, merge_overlapping, merge_min_iou, "
    "overlap_min_extent, preset, "
    "description";

}  // namespace

const char* to_string(Gate3d gate) {
  switch (gate) {
    case Gate3d::off:
      return "off";
    case Gate3d::iou:
      return "iou";
    case Gate3d::centre_distance:
      return "centre_distance";
  }
  return "?";
}

const char* to_string(PositionUpdate update) {
  switch (update) {
    case PositionUpdate::best_observation:
      return "best_observation";
    case PositionUpdate::weighted_mean:
      return "weighted_mean";
  }
  return "?";
}

std::optional<Gate3d> parse_gate_3d(std::string_view name) {
  for (const Gate3d g : {Gate3d::off, Gate3d::iou, Gate3d::centre_distance})
    if (name == to_string(g)) return g;
  return std::nullopt;
}

std::optional<PositionUpdate> parse_position_update(std::string_view name) {
  for (const PositionUpdate p : {PositionUpdate::best_observation, PositionUpdate::weighted_mean})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

void validate(const OisConfig& c) {
  const std::string where = "ois config: ";
  require(std::isfinite(c.d_min) && c.d_min >= 0.0, where, "d_min", "must be >= 0");
  require(std::isfinite(c.d_max) && c.d_max > c.d_min, where, "d_max", "must be greater than d_min");
  require(c.poc_weight >= 0.0 && c.poc_weight <= 1.0, where, "poc_weight", "must be in [0, 1]");
  require(c.k_nearest >= 1 && c.k_nearest <= 1000, where, "k_nearest", "must be in [1, 1000]");
  require(c.iou_threshold >= 0.0 && c.iou_threshold < 1.0, where, "iou_threshold", "must be in [0, 1)");
  require(std::isfinite(c.near_plane) && c.near_plane > 0.0 && c.near_plane <= 10.0, where, "near_plane",
          "must be in (0, 10] m");
  require(std::isfinite(c.grid_cell_size) && c.grid_cell_size >= 0.01 && c.grid_cell_size <= 1000.0, where,
          "grid_cell_size", "must be in [0.01, 1000] m");
  require(c.gate_3d_min_iou >= 0.0 && c.gate_3d_min_iou < 1.0, where, "gate_3d_min_iou", "must be in [0, 1)");
  require(
      std::isfinite(c.gate_3d_max_distance) && c.gate_3d_max_distance > 0.0 && c.gate_3d_max_distance <= 10.0,
      where, "gate_3d_max_distance", "must be in (0, 10]");
  require(c.merge_min_iou >= 0.0 && c.merge_min_iou < 1.0, where, "merge_min_iou", "must be in [0, 1)");
  require(std::isfinite(c.overlap_min_extent) && c.overlap_min_extent >= 0.0 && c.overlap_min_extent <= 10.0,
          where, "overlap_min_extent", "must be in [0, 10] m");
}

std::optional<OisConfig> ois_preset(std::string_view name) {
  OisConfig c;  // the paper's rule
  if (name == "ois") return c;
  if (name == "ois-clean") {
    c.gate_3d = Gate3d::iou;
    c.gate_3d_min_iou = 0.2;
    c.position_update = PositionUpdate::weighted_mean;
    c.merge_overlapping = true;
    c.merge_min_iou = 0.1;
    c.overlap_min_extent = 0.3;
    return c;
  }
  return std::nullopt;
}

OisConfig load_ois_config(const std::filesystem::path& path) {
  return parse_ois_config(read_input_file(path, InputFileKind::config), path.string());
}

OisConfig parse_ois_config(std::string_view text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = io::parse_json(text, source, io::JsonKind::config);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(source + ": malformed JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(source + ": malformed JSON: " + e.what());
  }
  if (!doc.is_object()) throw ConfigError(source + ": the config must be a JSON object");
  const std::string where = source + ": ";
  OisConfig c;
  if (const auto p = doc.find("preset"); p != doc.end()) {
    const std::string name = read_string(*p, where, "preset");
    const auto base = ois_preset(name);
    require(base.has_value(), where, "preset",
            "unknown preset " + in_quotes(name) + " (known: ois, ois-clean)");
    c = *base;
  }
  for (const auto& [key, value] : doc.items()) {
    if (key == "preset") {
      continue;
    } else if (key == "description") {
      read_string(value, where, key);
    } else if (key == "d_min") {
      c.d_min = read_number(value, where, key);
    } else if (key == "d_max") {
      c.d_max = read_number(value, where, key);
    } else if (key == "poc_weight") {
      c.poc_weight = read_number(value, where, key);
    } else if (key == "iou_threshold") {
      c.iou_threshold = read_number(value, where, key);
    } else if (key == "near_plane") {
      c.near_plane = read_number(value, where, key);
    } else if (key == "grid_cell_size") {
      c.grid_cell_size = read_number(value, where, key);
    } else if (key == "k_nearest") {
      require(value.is_number_integer(), where, key, "must be an integer");
      const auto k = value.get<std::int64_t>();
      require(k >= 1 && k <= 1000, where, key, "must be in [1, 1000]");
      c.k_nearest = static_cast<std::size_t>(k);
    } else if (key == "gate_3d") {
      const auto g = parse_gate_3d(read_string(value, where, key));
      require(g.has_value(), where, key, "must be \"off\", \"iou\" or \"centre_distance\"");
      c.gate_3d = *g;
    } else if (key == "gate_3d_min_iou") {
      c.gate_3d_min_iou = read_number(value, where, key);
    } else if (key == "gate_3d_max_distance") {
      c.gate_3d_max_distance = read_number(value, where, key);
    } else if (key == "position_update") {
      const auto p = parse_position_update(read_string(value, where, key));
      require(p.has_value(), where, key, "must be \"best_observation\" or \"weighted_mean\"");
      c.position_update = *p;
    } else if (key == "merge_overlapping") {
      require(value.is_boolean(), where, key, "must be true or false");
      c.merge_overlapping = value.get<bool>();
    } else if (key == "merge_min_iou") {
      c.merge_min_iou = read_number(value, where, key);
    } else if (key == "overlap_min_extent") {
      c.overlap_min_extent = read_number(value, where, key);
    } else {
      throw ConfigError(where + "unknown key " + in_quotes(key) + " (known: " + kKnownKeys + ")");
    }
  }
  try {
    validate(c);
  } catch (const ConfigError& e) {
    throw ConfigError(where + e.what());
  }
  return c;
}

OisConfig load_ois_config_or_preset(const std::string& name_or_path) {
  const ConfigText config = read_config_text(name_or_path, PresetKind::ois);
  if (!config.warning.empty()) spdlog::warn("{}", config.warning);
  return parse_ois_config(config.text, config.source);
}

std::string ois_config_json(const OisConfig& c) {
  std::string out;
  io::JsonWriter w([&](std::string_view s) { out.append(s); });
  w.raw("{\"d_min\": ").number(c.d_min);
  w.raw(", \"d_max\": ").number(c.d_max);
  w.raw(", \"poc_weight\": ").number(c.poc_weight);
  w.raw(", \"k_nearest\": ").integer(static_cast<std::int64_t>(c.k_nearest));
  w.raw(", \"iou_threshold\": ").number(c.iou_threshold);
  w.raw(", \"near_plane\": ").number(c.near_plane);
  w.raw(", \"grid_cell_size\": ").number(c.grid_cell_size);
  w.raw(", \"gate_3d\": ").string(to_string(c.gate_3d));
  w.raw(", \"gate_3d_min_iou\": ").number(c.gate_3d_min_iou);
  w.raw(", \"gate_3d_max_distance\": ").number(c.gate_3d_max_distance);
  w.raw(", \"position_update\": ").string(to_string(c.position_update));
  w.raw(", \"merge_overlapping\": ").raw(c.merge_overlapping ? "true" : "false");
  w.raw(", \"merge_min_iou\": ").number(c.merge_min_iou);
  w.raw(", \"overlap_min_extent\": ").number(c.overlap_min_extent);
  w.raw('}');
  w.flush();
  return out;
}

}  // namespace scoretrack::persist
