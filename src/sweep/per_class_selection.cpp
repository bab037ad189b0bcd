#include "scoretrack/sweep/per_class_selection.hpp"

#include <cmath>
#include <limits>

#include "scoretrack/core/error.hpp"

namespace scoretrack::sweep {
namespace {

bool better(double a, double b, const RankMetric& metric) {
  if (std::isnan(a)) return false;
  if (std::isnan(b)) return true;
  return metric.higher_is_better() ? a > b : a < b;
}

bool is_gate(const std::string& name) {
  return name.starts_with("max_distance.");
}

// Same value for every parameter that is not a per-class gate.
bool same_shared_params(const SweepRow& a, const SweepRow& b) {
  std::map<std::string, std::string> pa, pb;
  for (const auto& [n, v] : a.params)
    if (!is_gate(n)) pa[n] = v;
  for (const auto& [n, v] : b.params)
    if (!is_gate(n)) pb[n] = v;
  return pa == pb;
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json metrics_json(const eval::EvalResult& r,
                                    const std::optional<eval::ExtraMetrics>& extra) {
  nlohmann::ordered_json j;
  nlohmann::ordered_json mean = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < eval::kNumMetrics; ++k)
    mean[std::string(eval::kMetricNames[k])] = number_or_null(r.aggregated[k]);
  j["metrics"] = mean;
  for (const auto m : {eval::Metric::amota, eval::Metric::mota}) {
    nlohmann::ordered_json per = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
      per[std::string(kClassNames[c])] = number_or_null(r.label_metrics[eval::metric_index(m)][c]);
    }
    j[std::string(eval::metric_name(m))] = per;
  }
  if (extra) {
    j["extra_metrics"] = extra_metrics_json(make_extra_row_metrics(*extra));  // a row's form of them
  }
  return j;
}

}  // namespace

void check_per_class_metric(const RankMetric& metric) {
  if (!metric.has_class_values()) {
    throw ConfigError(concat(
        "--per-class ranks classes by amota, mota, hota or idf1 (the per-class metrics a sweep keeps), not ",
        metric.name()));
  }
}

double class_metric(const SweepRow& row, const RankMetric& metric, ObjectClass cls) {
  return metric.class_value(row, cls);
}

std::array<std::size_t, kNumTrackingClasses> best_rows_per_class(const std::vector<SweepRow>& rows,
                                                                 const RankMetric& metric) {
  if (rows.empty()) throw Error("per-class selection needs at least one result row");
  std::array<std::size_t, kNumTrackingClasses> best{};
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const auto cls = static_cast<ObjectClass>(c);
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const double v = class_metric(rows[i], metric, cls), b = class_metric(rows[best[c]], metric, cls);
      if (better(v, b, metric)) best[c] = i;  // strict: the first (lowest index) of equal rows stays
    }
  }
  return best;
}

tracking::TrackerConfig row_config(const SweepRow& row, const tracking::TrackerConfig& base) {
  return tracking::apply_config_json(base, row.config, "results row " + std::to_string(row.index));
}

tracking::TrackerConfig combine_max_distance(const std::vector<SweepRow>& rows, std::size_t best,
                                             const RankMetric& metric, const tracking::TrackerConfig& base) {
  tracking::TrackerConfig combined = row_config(rows[best], base);
  combined.per_class.clear();  // one shared tracker, by definition
  for (const auto& [name, value] : rows[best].params) {
    if (!is_gate(name)) continue;
    const auto cls = parse_class(name.substr(13));
    if (!cls || !is_tracking_class(*cls)) continue;  // gates of untracked-output classes do not score
    std::size_t pick = best;  // a better row for this class must beat the overall best row's value
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!same_shared_params(rows[i], rows[best])) continue;
      const double v = class_metric(rows[i], metric, *cls), b = class_metric(rows[pick], metric, *cls);
      if (better(v, b, metric)) pick = i;
    }
    for (const auto& [n, v] : rows[pick].params)
      if (n == name) tracking::set_parameter(combined, name, v);
  }
  tracking::validate(combined);
  return combined;
}

tracking::TrackerConfig combine_per_class(const std::vector<SweepRow>& rows,
                                          const std::array<std::size_t, kNumTrackingClasses>& class_rows,
                                          std::size_t best, const tracking::TrackerConfig& base) {
  tracking::TrackerConfig combined = row_config(rows[best], base);
  combined.per_class.clear();
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const auto cls = static_cast<ObjectClass>(c);
    if (!combined.output_classes.contains(cls)) continue;
    const tracking::TrackerConfig row = row_config(rows[class_rows[c]], base);
    // The row measured this class with its own entry when it had one (a base config with per_class).
    tracking::TrackerConfig own = row;
    for (const auto& e : row.per_class)
      if (e.cls == cls) own = e.config;
    own = tracking::class_only(std::move(own), cls);
    own.max_boxes_per_sample = combined.max_boxes_per_sample;
    combined.per_class.push_back({cls, std::move(own)});
  }
  tracking::validate(combined);
  return combined;
}

PerClassOutcome evaluate_per_class(const SweepData& data, const std::vector<SweepRow>& rows, std::size_t best,
                                   const RankMetric& metric, const tracking::TrackerConfig& base,
                                   unsigned eval_threads) {
  PerClassOutcome out;
  out.class_rows = best_rows_per_class(rows, metric);
  out.per_class_config = combine_per_class(rows, out.class_rows, best, base);
  auto per_class =
      evaluate_results(data, track_in_memory(*data.detections, out.per_class_config), eval_threads);
  out.per_class_tracking = std::move(per_class.result);
  out.per_class_extra = std::move(per_class.extra);
  out.single_config = combine_max_distance(rows, best, metric, base);
  auto single = evaluate_results(data, track_in_memory(*data.detections, out.single_config), eval_threads);
  out.single_config_result = std::move(single.result);
  out.single_config_extra = std::move(single.extra);
  return out;
}

nlohmann::ordered_json per_class_report(const std::vector<SweepRow>& rows, std::size_t best,
                                        const RankMetric& metric, const PerClassOutcome& outcome) {
  nlohmann::ordered_json j;
  const std::string name(metric.name());
  j["metric"] = name;
  nlohmann::ordered_json classes = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const SweepRow& r = rows[outcome.class_rows[c]];
    nlohmann::ordered_json e;
    e["index"] = r.index;
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const auto& [n, v] : r.params) params[n] = v;
    e["params"] = params;
    e[name] = number_or_null(class_metric(r, metric, static_cast<ObjectClass>(c)));
    e["config"] = r.config;
    classes[std::string(kClassNames[c])] = e;
  }
  j["classes"] = classes;
  nlohmann::ordered_json best_row;
  best_row["index"] = rows[best].index;
  best_row[name] = number_or_null(metric.value(rows[best]));
  j["best_single_row"] = best_row;
  j["per_class_tracking"] = metrics_json(outcome.per_class_tracking, outcome.per_class_extra);
  j["per_class_tracking"]["config"] = tracking::to_json(outcome.per_class_config);
  j["per_class_tracking"]["note"] =
      "each class tracked on its own with its best row's parameters (per_class entries); written to "
      "best.json; evaluated";
  j["single_config"] = metrics_json(outcome.single_config_result, outcome.single_config_extra);
  j["single_config"]["config"] = tracking::to_json(outcome.single_config);
  j["single_config"]["note"] =
      "best row with per-class max_distance from the best row per class among rows sharing every other "
      "parameter: one shared tracker; evaluated";
  return j;
}

}  // namespace scoretrack::sweep
