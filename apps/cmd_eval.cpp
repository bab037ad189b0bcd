// scoretrack eval: the nuScenes tracking evaluation of a tracking submission against the tables.
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/metrics_output.hpp"
#include "scoretrack/io/atomic_file.hpp"

namespace scoretrack::app {
namespace {

struct EvalArgs {
  std::string results, dataroot, version = "v1.0-trainval", split = "val", output_dir, scenes, config;
  std::string compat = "1.4";
  bool per_scene = false;
  unsigned threads = 0;
};

std::vector<std::string> comma_list(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto comma = s.find(',', start);
    auto item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(std::move(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void run_eval(const EvalArgs& a) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  eval::EvalOptions options;
  options.threads = a.threads;
  if (a.compat == "1.4" || a.compat == "1.4.0") {
    options.compat = eval::MotmetricsCompat::v1_4;
  } else if (a.compat == "1.1" || a.compat == "1.1.3") {
    options.compat = eval::MotmetricsCompat::v1_1;
  } else {
    throw ConfigError("--motmetrics-compat: expected 1.4 or 1.1, got '" + a.compat + "'");
  }
  const eval::EvalConfig cfg =
      a.config.empty() ? eval::default_eval_config() : eval::load_eval_config(a.config);
  if (!std::filesystem::is_regular_file(a.results))
    throw InputError(a.results, "", "results file does not exist");
  io::check_output_directory(a.output_dir, "--output-dir");

  eval::GtLoadRequest req{a.dataroot, a.version, a.split, comma_list(a.scenes)};
  if (!a.scenes.empty() && req.scenes.empty()) throw ConfigError("--scenes: no scene names given");
  // The tables and the submission are independent reads: load them side by side.
  auto results_future =
      std::async(std::launch::async, [&] { return eval::read_tracking_submission(a.results); });
  eval::GroundTruth gt;
  try {
    gt = eval::load_ground_truth(req);
  } catch (...) {
    if (results_future.valid()) results_future.wait();
    throw;
  }
  spdlog::info("ground truth: {} scenes, {} samples ({:.2f} s)", gt.scenes.size(), gt.num_samples(),
               std::chrono::duration<double>(clock::now() - start).count());
  eval::TrackingResults results = results_future.get();
  eval::validate_tracking_results(results, gt, cfg, a.results);
  spdlog::info("results: {} samples ({:.2f} s)", results.samples.size(),
               std::chrono::duration<double>(clock::now() - start).count());

  eval::FilterCounts gc, pc;
  const auto scenes = eval::build_scene_tracks(gt, results, cfg, &gc, &pc, options.threads);
  spdlog::info("GT boxes: {} -> range {} -> points {} -> racks {} -> interpolated {}", gc.total,
               gc.after_range, gc.after_points, gc.after_racks, gc.after_interpolation);
  spdlog::info("predicted boxes: {} -> range {} -> racks {} -> interpolated {}", pc.total, pc.after_range,
               pc.after_racks, pc.after_interpolation);
  eval::EvalResult result = eval::evaluate_tracks(scenes, cfg, options);
  result.meta_json = results.meta_json;

  std::vector<std::pair<std::string, eval::EvalResult>> per_scene;
  if (a.per_scene) {
    per_scene.reserve(scenes.size());
    for (const auto& s : scenes) per_scene.emplace_back(s.name, eval::evaluate_tracks({s}, cfg, options));
  }

  // Everything is computed before the first byte is written; all files appear together or none.
  const std::filesystem::path out_dir = a.output_dir;
  std::filesystem::create_directories(out_dir);
  std::vector<std::pair<std::filesystem::path, std::string>> files = {
      {out_dir / "metrics_summary.json", eval::metrics_summary_json(result)},
      {out_dir / "metrics_details.json", eval::metrics_details_json(result)}};
  if (a.per_scene)
    files.emplace_back(out_dir / "metrics_per_scene.json", eval::per_scene_metrics_json(per_scene));
  std::vector<io::AtomicFile> pending;
  pending.reserve(files.size());
  for (const auto& [path, text] : files) {
    pending.emplace_back(path);
    pending.back().write(text);
  }
  for (auto& f : pending) f.commit();

  std::cout << eval::format_metrics_table(result) << std::flush;
  spdlog::info("wrote {} ({:.2f} s in total)", (out_dir / "metrics_summary.json").string(),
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
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->callback([args] { run_eval(*args); });
}

}  // namespace scoretrack::app
