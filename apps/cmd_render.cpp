// scoretrack render: bird's-eye pictures of one scene with the evaluation's TP / FP / FN / id switches.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "python_script.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/event_log.hpp"
#include "scoretrack/io/atomic_file.hpp"

namespace scoretrack::app {
namespace {

struct RenderArgs {
  std::string results, dataroot, version = "v1.0-trainval", split = "val", scene, cls, frames, out, config;
  std::string compat = "1.4";
  int trail = 5;
  unsigned threads = 0;
};

void run_render(const RenderArgs& a) {
  eval::EventLogRequest request;
  if (a.compat == "1.4" || a.compat == "1.4.0")
    request.compat = eval::MotmetricsCompat::v1_4;
  else if (a.compat == "1.1" || a.compat == "1.1.3")
    request.compat = eval::MotmetricsCompat::v1_1;
  else
    throw ConfigError("--motmetrics-compat: expected 1.4 or 1.1, got '" + a.compat + "'");
  if (!a.cls.empty() && !parse_class(a.cls)) throw ConfigError("--class: unknown class '" + a.cls + "'");
  const auto script = find_script("render_scene.py");
  require_matplotlib("render");
  const eval::EvalConfig cfg =
      a.config.empty() ? eval::default_eval_config() : eval::load_eval_config(a.config);
  if (!std::filesystem::is_regular_file(a.results))
    throw InputError(a.results, "", "results file does not exist");

  // The whole split is evaluated: its score thresholds decide which boxes the events of the scene count.
  const eval::GroundTruth gt = eval::load_ground_truth({a.dataroot, a.version, a.split, {}});
  bool found = false;
  for (const auto& s : gt.scenes) found = found || s.name == a.scene;
  if (!found) throw ConfigError("--scene: '" + a.scene + "' is not a scene of split '" + a.split + "'");
  const eval::TrackingResults results = eval::load_tracking_results(a.results, gt, cfg);
  const auto scenes = eval::build_scene_tracks(gt, results, cfg, nullptr, nullptr, a.threads, true);
  eval::EvalOptions options;
  options.threads = a.threads;
  options.compat = request.compat;
  const eval::EvalResult result = eval::evaluate_tracks(scenes, cfg, options);
  request.scenes = {a.scene};

  std::filesystem::create_directories(a.out);
  const auto events = std::filesystem::path(a.out) / ("events_" + a.scene + ".json");
  io::write_file_atomically(events, eval::event_log_json(gt, scenes, result, cfg, request));
  std::vector<std::string> script_args = {
      events.string(), "--scene", a.scene, "--out", a.out, "--trail", std::to_string(a.trail)};
  if (!a.cls.empty()) script_args.insert(script_args.end(), {"--class", a.cls});
  if (!a.frames.empty()) script_args.insert(script_args.end(), {"--frames", a.frames});
  run_python_script(script, script_args, "render");
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render",
                                 "Bird's-eye pictures of a scene with the evaluation's TP/FP/FN/id switches");
  cmd->add_option("--results", args->results, "Tracking submission JSON")->required();
  cmd->add_option("--dataroot", args->dataroot, "nuScenes data root (holds VERSION/*.json)")->required();
  cmd->add_option("--version", args->version, "Database version folder")->capture_default_str();
  cmd->add_option("--split", args->split, "Split evaluated (its thresholds decide what counts)")
      ->capture_default_str();
  cmd->add_option("--scene", args->scene, "Scene name")->required();
  cmd->add_option("--class", args->cls, "Only this class (default: all evaluated classes)");
  cmd->add_option("--frames", args->frames, "A:B, frames A to B-1 (default: all)");
  cmd->add_option("--trail", args->trail, "Frames of track history drawn")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Folder for the PNGs and the scene's events file")->required();
  cmd->add_option("--config", args->config, "Evaluation config JSON (default: tracking_nips_2019)");
  cmd->add_option("--motmetrics-compat", args->compat, "motmetrics matching rule: 1.4 or 1.1")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args] { run_render(*args); });
}

}  // namespace scoretrack::app
