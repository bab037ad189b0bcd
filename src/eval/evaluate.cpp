#include "scoretrack/eval/evaluate.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include "parallel_for.hpp"
#include "scoretrack/core/nan.hpp"
#include "scoretrack/eval/numpy_compat.hpp"

namespace scoretrack::eval {
namespace {

// MOT_METRIC_MAP order of the label metrics taken at the best threshold.
constexpr std::array<Metric, 15> kLabelMetrics = {
    Metric::gt, Metric::tp, Metric::motar, Metric::mota, Metric::motp,   Metric::faf, Metric::mt, Metric::ml,
    Metric::fp, Metric::fn, Metric::ids,   Metric::frag, Metric::recall, Metric::tid, Metric::lgd};

}  // namespace

EvalResult evaluate_tracks(const std::vector<SceneTracks>& scenes, const EvalConfig& cfg,
                           const EvalOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const unsigned threads = resolve_threads(options.threads);

  std::vector<std::unique_ptr<ClassEvaluation>> classes(kNumTrackingClasses);
  // Stage 1 per class: track structures and the unthresholded run that fixes the thresholds.
  parallel_for(kNumTrackingClasses, threads, [&](std::size_t c) {
    classes[c] = std::make_unique<ClassEvaluation>(scenes, static_cast<ObjectClass>(c), cfg, options.compat,
                                                   options.distance_rounding);
    classes[c]->compute_thresholds();
  });
  // Stage 2: every (class, distinct threshold) run is independent.
  std::vector<std::vector<double>> distinct(kNumTrackingClasses);
  std::vector<std::vector<ThresholdMetrics>> runs(kNumTrackingClasses);
  std::vector<std::pair<std::size_t, std::size_t>> jobs;
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    distinct[c] = classes[c]->distinct_thresholds();
    runs[c].resize(distinct[c].size());
    for (std::size_t k = 0; k < distinct[c].size(); ++k) jobs.emplace_back(c, k);
  }
  parallel_for(jobs.size(), threads, [&](std::size_t i) {
    const auto [c, k] = jobs[i];
    runs[c][k] = classes[c]->run(distinct[c][k]);
  });

  EvalResult res;
  res.cfg = cfg.source;
  for (auto& row : res.label_metrics) row.fill(kNaN);
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    res.details[c] = classes[c]->assemble(runs[c]);
    const ClassMetricData& md = res.details[c];
    // Best threshold: first index of the maximal non-NaN MOTA (nanargmax).
    const auto& mota = md[Metric::mota];
    std::ptrdiff_t best = -1;
    for (std::size_t t = 0; t < mota.size(); ++t) {
      if (std::isnan(mota[t])) continue;
      if (best < 0 || mota[t] > mota[static_cast<std::size_t>(best)]) best = static_cast<std::ptrdiff_t>(t);
    }
    if (best >= 0) {
      for (const Metric m : kLabelMetrics) {
        res.label_metrics[metric_index(m)][c] = md[m][static_cast<std::size_t>(best)];
      }
    }
    // AMOTA / AMOTP: means over all entries, unachieved ones at their worst value.
    const std::pair<Metric, Metric> averaged[] = {{Metric::amota, Metric::motar},
                                                  {Metric::amotp, Metric::motp}};
    for (const auto& [avg, per] : averaged) {
      std::vector<double> values = md[per];
      bool all_nan = true;
      for (const double v : values) all_nan = all_nan && std::isnan(v);
      double value = kNaN;
      if (!all_nan) {
        for (double& v : values)
          if (std::isnan(v)) v = cfg.metric_worst[metric_index(avg)];
        value = numpy::nanmean(values);
      }
      res.label_metrics[metric_index(avg)][c] = value;
    }
  }
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    const auto m = static_cast<Metric>(k);
    const bool summed = m == Metric::mt || m == Metric::ml || m == Metric::tp || m == Metric::fp ||
                        m == Metric::fn || m == Metric::ids || m == Metric::frag;
    res.aggregated[k] = summed ? numpy::nansum(res.label_metrics[k]) : numpy::nanmean(res.label_metrics[k]);
  }
  res.eval_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

EvalResult evaluate(const GroundTruth& gt, const TrackingResults& results, const EvalConfig& cfg,
                    const EvalOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const auto scenes = build_scene_tracks(gt, results, cfg, nullptr, nullptr, options.threads);
  EvalResult res = evaluate_tracks(scenes, cfg, options);
  res.meta_json = results.meta_json;
  res.eval_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace scoretrack::eval
