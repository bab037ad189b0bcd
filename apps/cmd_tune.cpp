#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include "cache_flags.hpp"
#include "cli_checks.hpp"
#include "commands.hpp"
#include "python_script.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/staging_directory.hpp"
#include "scoretrack/tune/search_method.hpp"
#include "scoretrack/tune/tune.hpp"
#include "scoretrack/tune/tune_report.hpp"

namespace scoretrack::app {
namespace {

struct TuneArgs {
  tune::TuneOptions options;
  std::string metric = "amota", scenes;
  GtCacheFlags cache;
};

std::vector<std::string> split_scenes(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto comma = s.find(',', start);
    const auto item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void run_tune_command(TuneArgs& a) {
  auto& o = a.options;
  if (a.metric != "amota" && a.metric != "hota")
    throw ConfigError("tune: --metric must be amota or hota, not '" + excerpt(a.metric) + "'");
  o.metric = a.metric == "amota" ? tune::TuneMetric::amota : tune::TuneMetric::hota;
  o.inputs.scenes = split_scenes(a.scenes);
  o.inputs.gt_cache = a.cache.options();
  if (o.threads == 0) o.threads = std::max(1u, std::thread::hardware_concurrency());
  // Every parameter and output is checked before the inputs are read.
  (void)tune::search_method(o.search, o.max_rounds);
  io::check_output_file(o.out, "--out");
  o.base_config = tune::load_tune_base(o.base);
  std::filesystem::path plot_script;
  std::optional<io::StagingDirectory> report;
  const std::string report_what = "tune --report " + o.report_dir.string();
  if (!o.report_dir.empty()) {
    io::check_output_directory(o.report_dir, "--report");
    tune::check_report_and_out(o.report_dir, o.out);
    plot_script = find_script("plot_detector_stats.py");
    require_matplotlib("tune --report");
    // The report is drawn in a staging folder before OUT is written: a failing plot leaves neither a
    // half report under its name nor a replaced OUT.
    o.before_output = [&](const tune::TuneOutcome& outcome) {
      report.emplace(o.report_dir);
      tune::write_tune_report(outcome, o, report->path());
      run_python_script(plot_script,
                        {(report->path() / "detector_stats.json").string(), report->path().string()},
                        report_what);
    };
  }
  const auto outcome = tune::run_tune(o);
  if (report) report->publish();
  spdlog::info(
      "tune: {} {:.4f} -> {:.4f} on the tuning data ({} configs, {} read back from an earlier run, {:.1f} "
      "min{}) -> {}",
      a.metric, outcome.before.overall, outcome.after.overall, outcome.evaluations,
      outcome.evaluations_resumed, outcome.search_seconds / 60.0,
      outcome.budget_spent ? ", budget spent" : "", o.out.string());
  if (report) {
    spdlog::info("tune: report in {} (detector_stats.json, tune_report.md, *.png)", o.report_dir.string());
  }
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto args = std::make_shared<TuneArgs>();
  auto& o = args->options;
  auto* cmd =
      app.add_subcommand("tune", "Fit the Kalman tracker to a detector from annotated scenes (docs/tune.md)");
  cmd->add_option("--detections", o.inputs.detections, "Detection submission JSON of the annotated scenes")
      ->required();
  cmd->add_option("--dataroot", o.inputs.dataroot, "nuScenes root with the ground truth")->required();
  cmd->add_option("--version", o.inputs.version, "Database version folder")->capture_default_str();
  cmd->add_option("--split", o.inputs.split, "Split (official or splits.json)")->capture_default_str();
  cmd->add_option("--scenes", args->scenes, "Comma-separated scene names instead of --split");
  cmd->add_option("--base", o.base, "Kalman tracker config or preset to start from")->capture_default_str();
  cmd->add_option("--minutes", o.minutes, "Search budget (wall clock; resumed runs count)")
      ->check(number_in(0.01, 10080))
      ->capture_default_str();
  cmd->add_option("--metric", args->metric, "amota | hota")->capture_default_str();
  cmd->add_option("--threads", o.threads, "Configs evaluated at once (0 = hardware threads; at most 256)")
      ->check(thread_count())
      ->capture_default_str();
  cmd->add_option("--max-rounds", o.max_rounds, "Rounds of the coordinate search at most")
      ->check(integer_in<std::size_t>(1, 1000))
      ->capture_default_str();
  cmd->add_option("--search", o.search,
                  "coordinate (per class) | bobyqa | neldermead | sbplx (NLopt, on the overall score)")
      ->capture_default_str();
  cmd->add_option("--report", o.report_dir,
                  "Folder for the detector statistics, plots and before/after table");
  cmd->add_option("--out", o.out, "The tuned config to write (a config track --config takes)")->required();
  cmd->add_flag(
      "--ignore-extra-samples", o.ignore_extra_samples,
      "Skip detections of samples outside the split or --scenes (e.g. tune on a few scenes of a file)");
  args->cache.add_to(cmd, "Ground-truth cache folder (as eval --cache-dir)");
  cmd->callback([args, cmd] {
    // --scenes replaces the split: a --split given with it would be ignored (as eval refuses it).
    if (cmd->count("--split") && !args->scenes.empty())
      throw ConfigError("tune: give either --split or --scenes, not both");
    // The NLopt searches have no rounds: --max-rounds would be ignored.
    (void)tune::search_method(args->options.search, args->options.max_rounds);
    if (cmd->count("--max-rounds") && args->options.search != "coordinate")
      throw ConfigError("tune: --max-rounds bounds the coordinate search only, not --search " +
                        excerpt(args->options.search));
    run_tune_command(*args);
  });
}

}  // namespace scoretrack::app
