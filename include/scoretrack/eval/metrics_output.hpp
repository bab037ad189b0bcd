#pragma once
// The devkit's output files and console table for an EvalResult.
#include <string>
#include <utility>
#include <vector>

#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/extra_metrics.hpp"

namespace scoretrack::eval {

// metrics_summary.json: label_metrics, eval_time, cfg, the 17 aggregated metrics, meta (devkit layout),
// then "extra_metrics" when `extra` is given.
std::string metrics_summary_json(const EvalResult& result, const ExtraMetrics* extra = nullptr);
// metrics_details.json: per class, confidence, recall_hypo and the 15 per-threshold arrays.
std::string metrics_details_json(const EvalResult& result);
// print_final_metrics: per-class rows, aggregated results, eval time.
std::string format_metrics_table(const EvalResult& result);
// Per-scene metrics: {scene name: {"label_metrics": ..., <17 aggregated metrics>}}, plus "extra_metrics"
// from extra->scenes (same order) when given.
std::string per_scene_metrics_json(const std::vector<std::pair<std::string, EvalResult>>& scenes,
                                   const ExtraMetrics* extra = nullptr);

}  // namespace scoretrack::eval
