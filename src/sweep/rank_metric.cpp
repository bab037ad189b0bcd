#include "scoretrack/sweep/rank_metric.hpp"

#include <limits>
#include <string>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/nan.hpp"

namespace scoretrack::sweep {

std::optional<RankMetric> RankMetric::parse(std::string_view name) {
  for (std::size_t k = 0; k < eval::kNumMetrics; ++k) {
    if (eval::kMetricNames[k] == name) return RankMetric(static_cast<eval::Metric>(k));
  }
  for (std::size_t k = 0; k < kNumExtraMetrics; ++k) {
    if (eval::kExtraMetricNames[k] != name) continue;
    RankMetric m(eval::Metric::amota);
    m.extra_ = k;
    return m;
  }
  return std::nullopt;
}

std::string_view RankMetric::name() const {
  return is_extra() ? eval::kExtraMetricNames[extra_] : eval::metric_name(devkit_);
}

bool RankMetric::has_class_values() const {
  if (is_extra()) return extra_ == kExtraHota || extra_ == kExtraIdf1;
  return devkit_ == eval::Metric::amota || devkit_ == eval::Metric::mota;
}

bool RankMetric::higher_is_better() const {
  if (!is_extra()) return sweep::higher_is_better(devkit_);
  const auto n = name();
  return n != "idfp" && n != "idfn";  // the ratios and idtp: more is better
}

double RankMetric::value(const SweepRow& row) const {
  if (!is_extra()) return row.metric(devkit_);
  return row.extra ? row.extra->means[extra_] : kNaN;
}

double RankMetric::value(const eval::EvalResult& result, const eval::ExtraMetrics* extra) const {
  if (!is_extra()) return result.overall(devkit_);
  return extra ? eval::extra_metric_value(extra->hota_mean, extra->identity_mean, extra_) : kNaN;
}

double RankMetric::class_value(const SweepRow& row, ObjectClass cls) const {
  if (!has_class_values()) {
    throw ConfigError(
        concat("--per-class ranks classes by amota, mota, hota or idf1 (the per-class metrics a "
               "sweep keeps), not ",
               name()));
  }
  const std::size_t c = class_index(cls);
  if (!is_extra()) return devkit_ == eval::Metric::amota ? row.class_amota[c] : row.class_mota[c];
  if (!row.extra) return kNaN;
  return extra_ == kExtraHota ? row.extra->class_hota[c] : row.extra->class_idf1[c];
}

std::string rank_metric_names() {
  std::string s;
  for (const auto n : eval::kMetricNames) s += concat(s.empty() ? "" : ", ", n);
  for (const auto n : eval::kExtraMetricNames) s += concat(", ", n);
  return s;
}

}  // namespace scoretrack::sweep
