#pragma once
// The devkit's tracking evaluation config (configs/tracking_nips_2019.json): class ranges, the 2 m
// matching gate, the recall grid and the fallback values of undefined metrics.
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/core/presets.hpp"

namespace scoretrack::eval {

// The 17 reported metrics, in the devkit's TRACKING_METRICS order (the key order of metrics_summary.json).
enum class Metric : std::uint8_t {
  amota,
  amotp,
  recall,
  motar,
  gt,
  mota,
  motp,
  mt,
  ml,
  faf,
  tp,
  fp,
  fn,
  ids,
  frag,
  tid,
  lgd,
};
inline constexpr std::size_t kNumMetrics = 17;
inline constexpr std::array<std::string_view, kNumMetrics> kMetricNames = {
    "amota", "amotp", "recall", "motar", "gt",  "mota", "motp", "mt", "ml",
    "faf",   "tp",    "fp",     "fn",    "ids", "frag", "tid",  "lgd"};
constexpr std::string_view metric_name(Metric m) {
  return kMetricNames[static_cast<std::size_t>(m)];
}
constexpr std::size_t metric_index(Metric m) {
  return static_cast<std::size_t>(m);
}

struct EvalConfig {
  std::array<double, kNumTrackingClasses> class_range{};  // metres, by ObjectClass index
  double dist_th_tp = 2.0;                                // dist_fcn is always center_distance
  double min_recall = 0.1;
  std::size_t max_boxes_per_sample = 500;
  std::size_t num_thresholds = 40;
  std::array<double, kNumMetrics> metric_worst{};  // by Metric index; -1 = "computed specially"
  // Whether each metric_worst value is a JSON integer: the devkit's details then hold ints ("faf": 500).
  std::array<bool, kNumMetrics> metric_worst_is_integer{};
  // The config object as read, kept for the "cfg" entry of metrics_summary.json (values as written).
  nlohmann::ordered_json source;
};

// tracking_nips_2019, built in.
EvalConfig default_eval_config();

// Validates a config object: exactly the devkit's ten keys (tracking_names, pretty_tracking_names,
// tracking_colors, class_range, dist_fcn, dist_th_tp, min_recall, max_boxes_per_sample, metric_worst,
// num_thresholds); class_range and tracking_names cover exactly the 7 tracking classes; dist_fcn is
// center_distance. Throws ConfigError naming `source_name` and the key.
EvalConfig eval_config_from_json(const nlohmann::ordered_json& j, const std::string& source_name);
// A config file, or else an eval preset name ("tracking_nips_2019").
EvalConfig load_eval_config(const std::filesystem::path& name_or_path);
// The config of a text read_config_text gave (its warning, if any, is the caller's to log).
EvalConfig eval_config_from_text(const ConfigText& config);

}  // namespace scoretrack::eval
