#include "scoretrack/eval/run_evaluation.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <future>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/threads.hpp"
#include "scoretrack/eval/metrics_output.hpp"
#include "scoretrack/io/atomic_file.hpp"

namespace scoretrack::eval {

MotmetricsCompat parse_motmetrics_compat(std::string_view text, std::string_view flag) {
  if (text == "1.4" || text == "1.4.0") return MotmetricsCompat::v1_4;
  if (text == "1.1" || text == "1.1.3") return MotmetricsCompat::v1_1;
  throw ConfigError(concat(flag, ": expected 1.4 or 1.1, got '", excerpt(text), "'"));
}

DistanceRounding parse_distance_rounding_option(std::string_view text, std::string_view flag) {
  if (const auto r = parse_distance_rounding(text)) return *r;
  throw ConfigError(concat(flag, ": expected openblas-avx2, openblas-avx512, reference-blas or exact, got '",
                           excerpt(text), "'"));
}

PreparedEvaluation prepare_evaluation(const GtLoadRequest& request, const EvalConfig& cfg,
                                      const std::function<TrackingResults()>& read_results,
                                      const std::string& source, unsigned threads, bool keep_for_events,
                                      const GtCacheOptions* cache) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto since = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
  // The tables and the submission are independent reads: load them side by side.
  std::future<TrackingResults> results_future;
  try {
    results_future = std::async(std::launch::async, read_results);
  } catch (const std::system_error& e) {  // no thread for it: say what, not only the errno text
    throw thread_start_error(concat("reading ", source), 0, e);
  }
  GroundTruth gt;
  try {
    if (cache) {
      GtCacheOutcome outcome;
      gt = load_ground_truth_cached(request, *cache, &outcome);
      if (outcome.hit) spdlog::info("ground truth read from the cache {}", outcome.entry.string());
      if (outcome.written) spdlog::info("ground truth cached in {}", outcome.entry.string());
    } else {
      gt = load_ground_truth(request);
    }
  } catch (...) {
    if (results_future.valid()) results_future.wait();
    throw;
  }
  spdlog::info("ground truth: {} scenes, {} samples ({:.2f} s)", gt.scenes.size(), gt.num_samples(), since());
  TrackingResults results = results_future.get();
  validate_tracking_results(results, gt, cfg, source);
  spdlog::info("results: {} samples ({:.2f} s)", results.samples.size(), since());

  PreparedEvaluation prepared;
  prepared.scenes = build_scene_tracks(gt, results, cfg, &prepared.gt_counts, &prepared.pred_counts, threads,
                                       keep_for_events);
  prepared.meta_json = results.meta_json;
  spdlog::debug("scene tracks built ({:.2f} s)", since());
  const auto& gc = prepared.gt_counts;
  const auto& pc = prepared.pred_counts;
  spdlog::info("GT boxes: {} -> range {} -> points {} -> racks {} -> interpolated {}", gc.total,
               gc.after_range, gc.after_points, gc.after_racks, gc.after_interpolation);
  spdlog::info("predicted boxes: {} -> range {} -> racks {} -> interpolated {}", pc.total, pc.after_range,
               pc.after_racks, pc.after_interpolation);
  if (keep_for_events) prepared.gt = std::move(gt);
  return prepared;
}

EvaluationOutput run_evaluation(const PreparedEvaluation& prepared, const EvalConfig& cfg,
                                const EvalOptions& options, bool per_scene) {
  EvaluationOutput out;
  out.result = evaluate_tracks(prepared.scenes, cfg, options);
  out.result.meta_json = prepared.meta_json;
  if (per_scene) {
    out.per_scene.reserve(prepared.scenes.size());
    for (const auto& s : prepared.scenes)
      out.per_scene.emplace_back(s.name, evaluate_tracks({s}, cfg, options));
  }
  return out;
}

void write_evaluation_files(const std::filesystem::path& out_dir, const EvaluationOutput& output,
                            const ExtraMetrics* extra) {
  // Everything is formatted before the first byte is written; all files appear together or none.
  std::filesystem::create_directories(out_dir);
  std::vector<std::pair<std::filesystem::path, std::string>> files = {
      {out_dir / "metrics_summary.json", metrics_summary_json(output.result, extra)},
      {out_dir / "metrics_details.json", metrics_details_json(output.result)}};
  if (!output.per_scene.empty())
    files.emplace_back(out_dir / "metrics_per_scene.json", per_scene_metrics_json(output.per_scene, extra));
  std::vector<io::AtomicFile> pending;
  pending.reserve(files.size());
  for (const auto& [path, text] : files) {
    pending.emplace_back(path);
    pending.back().write(text);
  }
  for (auto& f : pending) f.commit();
}

}  // namespace scoretrack::eval
