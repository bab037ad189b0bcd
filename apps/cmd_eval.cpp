// scoretrack eval: the nuScenes tracking evaluation of a tracking submission against the tables.
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cache_flags.hpp"
#include "cli_checks.hpp"
#include "commands.hpp"
#include "python_script.hpp"
#include "run_flags.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/event_log.hpp"
#include "scoretrack/eval/extra_metrics.hpp"
#include "scoretrack/eval/extra_metrics_output.hpp"
#include "scoretrack/eval/gt_cache.hpp"
#include "scoretrack/eval/metrics_output.hpp"
#include "scoretrack/eval/run_evaluation.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/run_paths.hpp"
#include "scoretrack/io/staging_directory.hpp"

namespace scoretrack::app {
namespace {

struct EvalArgs {
  std::string results, dataroot, version = "v1.0-trainval", split = "val", output_dir, scenes, config;
  std::string compat = "1.4";
  std::string distance_rounding = "openblas-avx2";
  GtCacheFlags cache;
  bool per_scene = false;
  bool extra_metrics = false;
  std::string render_curves;
  std::string events;
  unsigned threads = 0;
};

void run_eval(const EvalArgs& a) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  eval::EvalOptions options;
  options.threads = a.threads;
  options.compat = eval::parse_motmetrics_compat(a.compat);
  options.distance_rounding = eval::parse_distance_rounding_option(a.distance_rounding);
  const eval::EvalConfig cfg =
      a.config.empty() ? eval::default_eval_config() : eval::load_eval_config(a.config);
  // Every output path is checked before any work, side outputs as the main one; none may replace
  // another or an input.
  io::check_run_paths("eval", {{"--results", a.results, io::PathRole::input},
                               {"--config", a.config, io::PathRole::config},
                               {"--output-dir",
                                a.output_dir,
                                io::PathRole::output_folder,
                                {"metrics_summary.json", "metrics_details.json", "metrics_per_scene.json"}},
                               {"--events", a.events, io::PathRole::output_new_folder},
                               {"--render-curves", a.render_curves, io::PathRole::output_folder, {"*.png"}}});
  if (!std::filesystem::is_regular_file(a.results))
    throw InputError(a.results, "", "results file does not exist");
  // A missing plotting dependency is reported before any work is done.
  std::filesystem::path curves_script;
  if (!a.render_curves.empty()) {
    curves_script = find_script("render_curves.py");
    require_matplotlib("--render-curves");
  }

  eval::GtLoadRequest req{a.dataroot, a.version, a.split, comma_list(a.scenes)};
  if (!a.scenes.empty() && req.scenes.empty()) throw ConfigError("--scenes: no scene names given");
  eval::GtCacheOptions cache = a.cache.options();
  const auto prepared = eval::prepare_evaluation(
      req, cfg, [&] { return eval::read_tracking_submission(a.results, options.threads, !a.events.empty()); },
      a.results, options.threads, !a.events.empty(), &cache);
  const auto output = eval::run_evaluation(prepared, cfg, options, a.per_scene);

  std::optional<eval::ExtraMetrics> extra;
  if (a.extra_metrics) {
    const auto extra_start = clock::now();
    extra = eval::compute_extra_metrics(prepared.scenes, output.result, cfg, a.per_scene, options.threads,
                                        options.distance_rounding);
    spdlog::info("HOTA and Identity ({:.2f} s)",
                 std::chrono::duration<double>(clock::now() - extra_start).count());
  }
  // Everything is computed before the first byte is written.
  std::string events;
  if (!a.events.empty()) {
    eval::EventLogRequest request;
    request.compat = options.compat;
    request.rounding = options.distance_rounding;
    events = eval::event_log_json(prepared.gt, prepared.scenes, output.result, cfg, request);
  }
  // The curves are drawn into a staging folder from a copy of the metrics files: if the script fails,
  // nothing of this run is left under its final names.
  std::optional<io::StagingDirectory> curves;
  if (!curves_script.empty()) {
    curves.emplace(a.render_curves);
    const auto input = curves->path() / ".metrics";
    eval::write_evaluation_files(input, output, extra ? &*extra : nullptr);
    run_python_script(curves_script,
                      {input.string(), "--out", curves->path().string(), "--shown-as", a.render_curves},
                      "--render-curves " + a.render_curves);
  }
  std::optional<io::AtomicFile> events_file;
  if (!a.events.empty()) {
    if (const auto folder = std::filesystem::path(a.events).parent_path(); !folder.empty())
      std::filesystem::create_directories(folder);  // e.g. inside --output-dir
    events_file.emplace(a.events);
    events_file->write(events);
  }
  eval::write_evaluation_files(a.output_dir, output, extra ? &*extra : nullptr);
  if (events_file) events_file->commit();
  if (curves) curves->publish();

  std::cout << eval::format_metrics_table(output.result);
  if (extra) std::cout << eval::format_extra_metrics_table(*extra);
  std::cout << std::flush;
  if (a.per_scene) {
    spdlog::info("wrote the metrics of each scene to {}",
                 (std::filesystem::path(a.output_dir) / "metrics_per_scene.json").string());
  }
  spdlog::info("wrote {} ({:.2f} s in total)",
               (std::filesystem::path(a.output_dir) / "metrics_summary.json").string(),
               std::chrono::duration<double>(clock::now() - start).count());
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand("eval", "nuScenes tracking evaluation (devkit tracking_nips_2019 metrics)");
  cmd->add_option("--results", args->results, "Tracking submission JSON")->required();
  cmd->add_option("--dataroot", args->dataroot, "nuScenes data root (holds VERSION/*.json)")->required();
  cmd->add_option("--version", args->version, "Database version folder")->capture_default_str();
  cmd->add_option("--split", args->split, "Split to evaluate (official, or a name from VERSION/splits.json)")
      ->capture_default_str();
  cmd->add_option("--output-dir", args->output_dir,
                  "Folder for metrics_summary.json and metrics_details.json")
      ->required();
  cmd->add_option("--scenes", args->scenes, "Comma-separated scene names instead of --split");
  cmd->add_option("--config", args->config, "Evaluation config JSON (default: tracking_nips_2019)");
  cmd->add_option(
         "--motmetrics-compat", args->compat,
         "motmetrics matching rule: 1.4 (devkit today) or 1.1 (<=1.1.3, published CenterPoint/CBMOT numbers)")
      ->capture_default_str();
  cmd->add_flag("--per-scene", args->per_scene,
                "Also write metrics_per_scene.json (the metrics of each scene)");
  cmd->add_option("--distance-rounding", args->distance_rounding,
                  "Whose last bits of the devkit's centre distances to reproduce: openblas-avx2 (numpy's "
                  "wheels and Debian's OpenBLAS on AVX2 CPUs), openblas-avx512, reference-blas or exact")
      ->capture_default_str();
  cmd->add_flag("--extra-metrics", args->extra_metrics,
                "Also compute TrackEval's HOTA (DetA, AssA, LocA, ...) and IDF1 per class at its best-MOTA "
                "threshold (\"extra_metrics\" in metrics_summary.json)");
  cmd->add_option("--render-curves", args->render_curves,
                  "Folder for the devkit's metric-against-recall curves (PNG, scripts/render_curves.py)");
  cmd->add_option("--events", args->events,
                  "Write every MATCH / SWITCH / FN / FP at each class's best-MOTA threshold, with positions "
                  "(JSON, docs/diagnostics.md)");
  args->cache.add_to(
      cmd,
      "Ground-truth cache folder (default $SCORETRACK_CACHE_DIR, $XDG_CACHE_HOME/scoretrack or "
      "~/.cache/scoretrack; databases under 32 MB of tables are cached only here)");
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores; at most 256)")
      ->check(thread_count())
      ->capture_default_str();
  cmd->callback([args, cmd] {
    // --scenes replaces the split: a --split given with it would be ignored.
    if (cmd->count("--split") && !args->scenes.empty())
      throw ConfigError("eval: give either --split or --scenes, not both");
    run_eval(*args);
  });
}

}  // namespace scoretrack::app
