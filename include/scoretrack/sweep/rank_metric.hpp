#pragma once
// What a sweep ranks by (--metric): one of the devkit's 17 mean metrics, or one of the 14 class means of
// eval --extra-metrics (hota, idf1, ...), which a sweep computes only when they are asked for.
#include <cstddef>
#include <optional>
#include <string_view>

#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/sweep/sweep_row.hpp"

namespace scoretrack::sweep {

class RankMetric {
 public:
  // Every devkit metric is a ranking metric (implicit, so eval::Metric::amota can be passed as is).
  RankMetric(eval::Metric m) : devkit_(m) {}  // NOLINT(google-explicit-constructor)
  // A devkit metric name or an extra-metrics name (eval::kExtraMetricNames); nullopt otherwise.
  static std::optional<RankMetric> parse(std::string_view name);

  std::string_view name() const;
  // Whether the value comes from the extra metrics (hota ... idfn) rather than the devkit's pass.
  bool is_extra() const { return extra_ != kNotExtra; }
  // amota, mota, hota and idf1: the metrics a row keeps per class.
  bool has_class_values() const;
  bool higher_is_better() const;

  // The mean metric of a row; NaN for an extra metric of a row without extra metrics.
  double value(const SweepRow& row) const;
  // The same for an evaluation (extra may be null).
  double value(const eval::EvalResult& result, const eval::ExtraMetrics* extra) const;
  // The value of `cls` in a row (has_class_values() metrics only; throws ConfigError otherwise).
  double class_value(const SweepRow& row, ObjectClass cls) const;

  bool operator==(const RankMetric&) const = default;

 private:
  static constexpr std::size_t kNotExtra = static_cast<std::size_t>(-1);
  eval::Metric devkit_ = eval::Metric::amota;
  std::size_t extra_ = kNotExtra;  // index in eval::kExtraMetricNames
};

// The names --metric accepts, for messages: "amota, amotp, ..., hota, ..., idfn".
std::string rank_metric_names();

}  // namespace scoretrack::sweep
