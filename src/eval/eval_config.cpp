#include "scoretrack/eval/eval_config.hpp"

#include <spdlog/spdlog.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/presets.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::eval {
namespace {

// Same content as configs/tracking_nips_2019.json (a test checks that they agree).
constexpr const char* kTrackingNips2019 = R"json(
{
  "tracking_names": [
    "bicycle",
    "bus",
    "car",
    "motorcycle",
    "pedestrian",
    "trailer",
    "truck"
  ],
  "pretty_tracking_names": {
    "bicycle": "Bicycle",
    "bus": "Bus",
    "car": "Car",
    "motorcycle": "Motorcycle",
    "pedestrian": "Pedestrian",
    "trailer": "Trailer",
    "truck": "Truck"
  },
  "tracking_colors": {
    "bicycle": "C9",
    "bus": "C2",
    "car": "C0",
    "motorcycle": "C6",
    "pedestrian": "C5",
    "trailer": "C3",
    "truck": "C1"
  },
  "class_range": {
    "car": 50,
    "truck": 50,
    "bus": 50,
    "trailer": 50,
    "pedestrian": 40,
    "motorcycle": 40,
    "bicycle": 40
  },
  "dist_fcn": "center_distance",
  "dist_th_tp": 2.0,
  "min_recall": 0.1,
  "max_boxes_per_sample": 500,
  "metric_worst": {
    "amota": 0.0,
    "amotp": 2.0,
    "recall": 0.0,
    "motar": 0.0,
    "mota": 0.0,
    "motp": 2.0,
    "mt": 0.0,
    "ml": -1.0,
    "faf": 500,
    "gt": -1,
    "tp": 0.0,
    "fp": -1.0,
    "fn": -1.0,
    "ids": -1.0,
    "frag": -1.0,
    "tid": 20,
    "lgd": 20
  },
  "num_thresholds": 40
}
)json";

constexpr std::array<std::string_view, 10> kKeys = {
    "tracking_names", "pretty_tracking_names", "tracking_colors", "class_range",   "dist_fcn", "dist_th_tp",
    "min_recall",     "max_boxes_per_sample",  "metric_worst",    "num_thresholds"};

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw ConfigError(source + ": " + excerpt(key) + ": " + what);
}

double number(const nlohmann::ordered_json& j, const std::string& source, const std::string& key) {
  if (!j.is_number()) fail(source, key, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(source, key, "must be finite");
  return v;
}

// An object keyed by exactly the 7 tracking class names.
void check_class_keys(const nlohmann::ordered_json& j, const std::string& source, const std::string& key) {
  if (!j.is_object()) fail(source, key, "must be an object keyed by the 7 tracking classes");
  std::set<std::string> seen;
  for (const auto& [name, value] : j.items()) {
    const auto c = parse_class(name);
    if (!c || !is_tracking_class(*c)) fail(source, key, "'" + excerpt(name) + "' is not a tracking class");
    seen.insert(name);
  }
  if (seen.size() != kNumTrackingClasses) fail(source, key, "must have exactly the 7 tracking classes");
}

}  // namespace

EvalConfig eval_config_from_json(const nlohmann::ordered_json& j, const std::string& source) {
  if (!j.is_object()) throw ConfigError(source + ": a config must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) fail(source, key, "unknown key");
  }
  for (const auto key : kKeys) {
    if (!j.contains(std::string(key))) fail(source, std::string(key), "missing key");
  }
  EvalConfig cfg;
  cfg.source = j;

  const auto& names = j.at("tracking_names");
  if (!names.is_array()) fail(source, "tracking_names", "must be a list");
  std::set<std::string> name_set;
  for (const auto& n : names) {
    if (!n.is_string()) fail(source, "tracking_names", "entries must be strings");
    const auto c = parse_class(n.get<std::string>());
    if (!c || !is_tracking_class(*c))
      fail(source, "tracking_names", "'" + excerpt(n.get<std::string>()) + "' is not a tracking class");
    name_set.insert(n.get<std::string>());
  }
  if (name_set.size() != kNumTrackingClasses || names.size() != kNumTrackingClasses) {
    fail(source, "tracking_names", "must list the 7 tracking classes once each");
  }
  check_class_keys(j.at("pretty_tracking_names"), source, "pretty_tracking_names");
  check_class_keys(j.at("tracking_colors"), source, "tracking_colors");
  check_class_keys(j.at("class_range"), source, "class_range");
  for (const auto& [name, value] : j.at("class_range").items()) {
    cfg.class_range[class_index(*parse_class(name))] = number(value, source, "class_range." + name);
  }
  if (j.at("dist_fcn") != "center_distance") fail(source, "dist_fcn", "only center_distance is supported");
  cfg.dist_th_tp = number(j.at("dist_th_tp"), source, "dist_th_tp");
  if (!(cfg.dist_th_tp > 0)) fail(source, "dist_th_tp", "must be positive");
  cfg.min_recall = number(j.at("min_recall"), source, "min_recall");
  if (!(cfg.min_recall >= 0 && cfg.min_recall <= 1)) fail(source, "min_recall", "must lie in [0, 1]");
  const auto& mb = j.at("max_boxes_per_sample");
  if (!mb.is_number_integer() || mb.get<long long>() < 0) {
    fail(source, "max_boxes_per_sample", "must be a non-negative integer");
  }
  cfg.max_boxes_per_sample = mb.get<std::size_t>();
  const auto& nt = j.at("num_thresholds");
  if (!nt.is_number_integer() || nt.get<long long>() < 2)
    fail(source, "num_thresholds", "must be an integer >= 2");
  cfg.num_thresholds = nt.get<std::size_t>();

  const auto& worst = j.at("metric_worst");
  if (!worst.is_object()) fail(source, "metric_worst", "must be an object");
  for (const auto& [name, value] : worst.items()) {
    const auto it = std::find(kMetricNames.begin(), kMetricNames.end(), name);
    if (it == kMetricNames.end()) fail(source, "metric_worst." + name, "unknown metric");
    const auto k = static_cast<std::size_t>(it - kMetricNames.begin());
    cfg.metric_worst[k] = number(value, source, "metric_worst." + name);
    cfg.metric_worst_is_integer[k] = value.is_number_integer();
  }
  for (const auto name : kMetricNames) {
    if (!worst.contains(std::string(name))) fail(source, "metric_worst." + std::string(name), "missing key");
  }
  return cfg;
}

EvalConfig default_eval_config() {
  return eval_config_from_json(nlohmann::ordered_json::parse(kTrackingNips2019), "tracking_nips_2019");
}

EvalConfig load_eval_config(const std::filesystem::path& name_or_path) {
  const ConfigText config = read_config_text(name_or_path.string(), PresetKind::eval);
  if (!config.warning.empty()) spdlog::warn("{}", config.warning);
  return eval_config_from_text(config);
}

EvalConfig eval_config_from_text(const ConfigText& config) {
  nlohmann::ordered_json j;
  try {
    j = io::parse_json<nlohmann::ordered_json>(config.text, config.source, io::JsonKind::config);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(config.source + ": malformed JSON at byte " + std::to_string(e.byte));
  } catch (const nlohmann::json::exception&) {  // out_of_range: a number beyond double's range
    throw ConfigError(config.source + ": a number is out of range");
  }
  return eval_config_from_json(j, config.source);
}

}  // namespace scoretrack::eval
