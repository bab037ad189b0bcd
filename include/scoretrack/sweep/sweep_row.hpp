#pragma once
// One line of a sweep's results: the configuration (grid parameters and the full effective tracker
// config) and its metrics. Rows are what results.jsonl / results.csv hold and what resume and merge
// read back. A row has eval --extra-metrics' HOTA and Identity figures only when the sweep computed them.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <optional>

#include <nlohmann/json.hpp>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/extra_metrics.hpp"
#include "scoretrack/eval/extra_metrics_output.hpp"

namespace scoretrack::sweep {

inline constexpr std::size_t kNumExtraMetrics = eval::kExtraMetricNames.size();
// The two extra metrics a row also keeps per class.
inline constexpr std::size_t kExtraHota = 0, kExtraIdf1 = 8;
static_assert(eval::kExtraMetricNames[kExtraHota] == "hota" && eval::kExtraMetricNames[kExtraIdf1] == "idf1");

// eval --extra-metrics' figures of a configuration: the 14 class means (hota ... idfn, as in
// metrics_summary.json's "extra_metrics") and HOTA and IDF1 per class (NaN for a class without GT).
struct ExtraRowMetrics {
  std::array<double, kNumExtraMetrics> means{};
  std::array<double, kNumTrackingClasses> class_hota{};
  std::array<double, kNumTrackingClasses> class_idf1{};
};

struct SweepRow {
  std::uint64_t index = 0;                                  // position in the grid
  std::vector<std::pair<std::string, std::string>> params;  // grid parameters, textual values
  nlohmann::json config;                                    // tracking::to_json of the effective config
  std::array<double, eval::kNumMetrics> metrics{};          // the mean metrics; NaN where undefined
  std::array<double, kNumTrackingClasses> class_amota{};
  std::array<double, kNumTrackingClasses> class_mota{};
  std::optional<ExtraRowMetrics> extra;  // when the sweep computed the extra metrics

  double metric(eval::Metric m) const { return metrics[eval::metric_index(m)]; }
};

SweepRow make_row(std::uint64_t index, std::vector<std::pair<std::string, std::string>> params,
                  nlohmann::json config, const eval::EvalResult& result,
                  const eval::ExtraMetrics* extra = nullptr);
ExtraRowMetrics make_extra_row_metrics(const eval::ExtraMetrics& extra);
// {"label_metrics": {"hota": {class: v}, "idf1": {class: v}}, "hota": v, ..., "idfn": v}, NaN as null:
// a row's "extra_metrics" value.
nlohmann::ordered_json extra_metrics_json(const ExtraRowMetrics& m);

// The identity of a configuration for resume and merge: the compact dump of its effective config.
std::string config_key(const nlohmann::json& config);

// One JSON object per line; NaN as null. The "extra_metrics" key only for a row that has them.
std::string to_jsonl_line(const SweepRow& row);
// Throws InputError naming `source` and `place` for a line that is not a sweep row.
SweepRow row_from_json(const nlohmann::json& j, const std::string& source, const std::string& place);
// The same, keeping the parameters in their written order (a plain json object sorts them by name).
SweepRow row_from_json(const nlohmann::ordered_json& j, const std::string& source, const std::string& place);

// CSV: index, one column per parameter name in `param_names`, the 17 metrics, amota.<class>,
// mota.<class>; with `extra_columns` then the 14 extra means, hota.<class>, idf1.<class> ("nan" in a
// row without them). Numbers in shortest round-trip form; NaN as "nan".
std::string csv_header(const std::vector<std::string>& param_names, bool extra_columns = false);
std::string csv_line(const SweepRow& row, const std::vector<std::string>& param_names,
                     bool extra_columns = false);

// Whether larger values of `m` are better (amota, mota, recall, ...) or smaller (ids, fp, motp, ...).
bool higher_is_better(eval::Metric m);

// Shortest round-trip decimal text of a double ("nan" for NaN).
std::string format_number(double v);

}  // namespace scoretrack::sweep
