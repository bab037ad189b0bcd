#include "scoretrack/persist/ois_config.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/json_writer.hpp"

namespace scoretrack::persist {
namespace {

void require(bool ok, const std::string& where, const std::string& key, const std::string& what) {
  if (!ok) throw ConfigError(where + "key '" + key + "': " + what);
}

double read_number(const nlohmann::json& value, const std::string& where, const std::string& key) {
  require(value.is_number(), where, key, "must be a number");
  const double v = value.get<double>();
  require(std::isfinite(v), where, key, "must be finite");
  return v;
}

}  // namespace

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
}

OisConfig load_ois_config(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path.string() + ": cannot open config file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(path.string() + ": malformed JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(path.string() + ": malformed JSON: " + e.what());
  }
  if (!doc.is_object()) throw ConfigError(path.string() + ": the config must be a JSON object");
  const std::string where = path.string() + ": ";
  OisConfig c;
  for (const auto& [key, value] : doc.items()) {
    if (key == "d_min") {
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
    } else {
      throw ConfigError(
          where + "unknown key '" + key +
          "' (known: d_min, d_max, poc_weight, k_nearest, iou_threshold, near_plane, grid_cell_size)");
    }
  }
  try {
    validate(c);
  } catch (const ConfigError& e) {
    throw ConfigError(where + e.what());
  }
  return c;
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
  w.raw('}');
  w.flush();
  return out;
}

}  // namespace scoretrack::persist
