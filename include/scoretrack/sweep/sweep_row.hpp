#pragma once
// One line of a sweep's results: the configuration (grid parameters and the full effective tracker
// config) and its metrics. Rows are what results.jsonl / results.csv hold and what resume and merge
// read back.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/eval/evaluate.hpp"

namespace scoretrack::sweep {

struct SweepRow {
  std::uint64_t index = 0;                                  // position in the grid
  std::vector<std::pair<std::string, std::string>> params;  // grid parameters, textual values
  nlohmann::json config;                                    // tracking::to_json of the effective config
  std::array<double, eval::kNumMetrics> metrics{};          // the mean metrics; NaN where undefined
  std::array<double, kNumTrackingClasses> class_amota{};
  std::array<double, kNumTrackingClasses> class_mota{};

  double metric(eval::Metric m) const { return metrics[eval::metric_index(m)]; }
};

SweepRow make_row(std::uint64_t index, std::vector<std::pair<std::string, std::string>> params,
                  nlohmann::json config, const eval::EvalResult& result);

// The identity of a configuration for resume and merge: the compact dump of its effective config.
std::string config_key(const nlohmann::json& config);

// One JSON object per line; NaN as null.
std::string to_jsonl_line(const SweepRow& row);
// Throws InputError naming `source` and `place` for a line that is not a sweep row.
SweepRow row_from_json(const nlohmann::json& j, const std::string& source, const std::string& place);
// The same, keeping the parameters in their written order (a plain json object sorts them by name).
SweepRow row_from_json(const nlohmann::ordered_json& j, const std::string& source, const std::string& place);

// CSV: index, one column per parameter name in `param_names`, the 17 metrics, amota.<class>,
// mota.<class>. Numbers in shortest round-trip form; NaN as "nan".
std::string csv_header(const std::vector<std::string>& param_names);
std::string csv_line(const SweepRow& row, const std::vector<std::string>& param_names);

// Whether larger values of `m` are better (amota, mota, recall, ...) or smaller (ids, fp, motp, ...).
bool higher_is_better(eval::Metric m);
std::optional<eval::Metric> parse_metric(std::string_view name);

// Shortest round-trip decimal text of a double ("nan" for NaN).
std::string format_number(double v);

}  // namespace scoretrack::sweep
