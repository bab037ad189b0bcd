#pragma once
// --per-class: with class gating every class is tracked independently and AMOTA is the mean of the
// per-class AMOTAs, so each class can take the parameters that are best for it. Two combinations are
// built, and both are evaluated, never assumed:
//  - the per-class config (best.json): the overall best row with a per_class entry for every written
//    class holding that class's best row, so `track --config best.json` tracks each class on its own;
//  - a single shared config: the overall best row, with each class's max_distance.<class> taken from the
//    row that is best for that class among the rows agreeing with it on every other parameter.
// HOTA and IDF1 work as AMOTA does here: eval --extra-metrics scores each class at its own MOTA threshold
// on its own boxes, and their class means are plain means over the classes, so a class tracked on its
// own keeps the value it had in its row.
#include <array>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "scoretrack/sweep/config_evaluation.hpp"
#include "scoretrack/sweep/rank_metric.hpp"
#include "scoretrack/sweep/sweep_row.hpp"

namespace scoretrack::sweep {

// The per-class value the selection ranks by: amota, mota, hota or idf1 (the per-class metrics rows
// keep; hota and idf1 are NaN in a row without extra metrics).
double class_metric(const SweepRow& row, const RankMetric& metric, ObjectClass cls);
// Throws ConfigError for other metrics.
void check_per_class_metric(const RankMetric& metric);

// Position in `rows` (ordered by grid index) of the best row per tracking class (NaN last, ties to the
// lower index).
std::array<std::size_t, kNumTrackingClasses> best_rows_per_class(const std::vector<SweepRow>& rows,
                                                                 const RankMetric& metric);

// The single-config combination around rows[best] (see above); `base` is the config the row configs
// are overlaid on (the sweep's base config).
tracking::TrackerConfig combine_max_distance(const std::vector<SweepRow>& rows, std::size_t best,
                                             const RankMetric& metric, const tracking::TrackerConfig& base);

// The per-class combination: rows[best]'s config with per_class entries from rows[class_rows[c]].
tracking::TrackerConfig combine_per_class(const std::vector<SweepRow>& rows,
                                          const std::array<std::size_t, kNumTrackingClasses>& class_rows,
                                          std::size_t best, const tracking::TrackerConfig& base);

// The tracker config of a row (its stored effective config over `base`).
tracking::TrackerConfig row_config(const SweepRow& row, const tracking::TrackerConfig& base);

struct PerClassOutcome {
  std::array<std::size_t, kNumTrackingClasses> class_rows{};  // positions in rows
  tracking::TrackerConfig per_class_config;                   // written to best.json
  eval::EvalResult per_class_tracking;                        // per_class_config, evaluated
  std::optional<eval::ExtraMetrics> per_class_extra;          // with SweepData::extra_metrics
  tracking::TrackerConfig single_config;
  eval::EvalResult single_config_result;  // evaluated
  std::optional<eval::ExtraMetrics> single_config_extra;
};

PerClassOutcome evaluate_per_class(const SweepData& data, const std::vector<SweepRow>& rows, std::size_t best,
                                   const RankMetric& metric, const tracking::TrackerConfig& base,
                                   unsigned eval_threads);

// best_per_class.json: the classes' chosen rows and configs and both combinations' evaluated metrics
// (with their "extra_metrics" when they were computed).
nlohmann::ordered_json per_class_report(const std::vector<SweepRow>& rows, std::size_t best,
                                        const RankMetric& metric, const PerClassOutcome& outcome);

}  // namespace scoretrack::sweep
