// scoretrack render: bird's-eye pictures of one scene with the evaluation's TP / FP / FN / id switches.
#include <spdlog/spdlog.h>

#include <charconv>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "python_script.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/event_log.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/run_paths.hpp"
#include "scoretrack/io/staging_directory.hpp"

namespace scoretrack::app {
namespace {

struct RenderArgs {
  std::string results, dataroot, version = "v1.0-trainval", split = "val", scene, cls, frames, out, config;
  std::string compat = "1.4";
  int trail = 5;
  unsigned threads = 0;
};

// --frames A:B (either side may be empty: the scene's first or last frame) as [start, stop); nullopt ends.
struct FrameRange {
  std::optional<long> start, stop;
};

FrameRange parse_frame_range(const std::string& text) {
  FrameRange r;
  if (text.empty()) return r;
  const auto colon = text.find(':');
  const auto bad = [&](const std::string& why) {
    throw ConfigError("--frames " + in_quotes(text) + ": " + why);
  };
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    bad("expected A:B (frames A to B-1)");
  const auto number = [&](std::string_view part) -> std::optional<long> {
    if (part.empty()) return std::nullopt;
    long v = 0;
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (ec != std::errc() || ptr != part.data() + part.size() || v < 0)
      bad("expected A:B with non-negative integers");
    return v;
  };
  r.start = number(std::string_view(text).substr(0, colon));
  r.stop = number(std::string_view(text).substr(colon + 1));
  if (r.start && r.stop && *r.start >= *r.stop)
    bad("the range is empty or reversed (frames A to B-1 need A < B)");
  if (r.stop && *r.stop == 0) bad("the range is empty");
  return r;
}

void run_render(const RenderArgs& a) {
  // Every parameter and output path is checked before the evaluation runs.
  eval::EventLogRequest request;
  if (a.compat == "1.4" || a.compat == "1.4.0")
    request.compat = eval::MotmetricsCompat::v1_4;
  else if (a.compat == "1.1" || a.compat == "1.1.3")
    request.compat = eval::MotmetricsCompat::v1_1;
  else
    throw ConfigError("--motmetrics-compat: expected 1.4 or 1.1, got " + in_quotes(a.compat));
  std::optional<ObjectClass> cls;
  if (!a.cls.empty()) {
    cls = parse_class(a.cls);
    if (!cls || !is_tracking_class(*cls))
      throw ConfigError("--class: " + in_quotes(a.cls) + " is not a nuScenes tracking class");
  }
  const FrameRange range = parse_frame_range(a.frames);
  io::check_run_paths(
      "render",
      {{"--results", a.results, io::PathRole::input},
       {"--config", a.config, io::PathRole::config},
       {"--out", a.out, io::PathRole::output_folder, {"events_" + a.scene + ".json", a.scene + "_*.png"}}});
  const auto script = find_script("render_scene.py");
  require_matplotlib("render");
  const eval::EvalConfig cfg =
      a.config.empty() ? eval::default_eval_config() : eval::load_eval_config(a.config);
  if (!std::filesystem::is_regular_file(a.results))
    throw InputError(a.results, "", "results file does not exist");

  // The whole split is evaluated: its score thresholds decide which boxes the events of the scene count.
  const eval::GroundTruth gt = eval::load_ground_truth({a.dataroot, a.version, a.split, {}});
  const eval::GtScene* scene = nullptr;
  for (const auto& s : gt.scenes)
    if (s.name == a.scene) scene = &s;
  if (!scene)
    throw ConfigError("--scene: " + in_quotes(a.scene) + " is not a scene of split " + in_quotes(a.split));
  const auto frames = static_cast<long>(scene->samples.size());
  if ((range.stop && *range.stop > frames) || (range.start && *range.start >= frames)) {
    throw ConfigError(concat("--frames ", in_quotes(a.frames), ": scene ", excerpt(a.scene),
                             " has frames 0 to ", std::to_string(frames - 1)));
  }
  if (cls) {
    bool has_class = false;
    for (const auto& s : gt.scenes)
      for (const auto& sample : s.samples)
        for (const auto& b : sample.boxes) has_class = has_class || b.name == *cls;
    if (!has_class)
      throw ConfigError(concat("--class ", excerpt(a.cls), ": not evaluated (split ", excerpt(a.split),
                               " has no ground truth of it)"));
  }
  const eval::TrackingResults results = eval::load_tracking_results(a.results, gt, cfg, true);
  const auto scenes = eval::build_scene_tracks(gt, results, cfg, nullptr, nullptr, a.threads, true);
  eval::EvalOptions options;
  options.threads = a.threads;
  options.compat = request.compat;
  const eval::EvalResult result = eval::evaluate_tracks(scenes, cfg, options);
  request.scenes = {a.scene};

  // The events file and the pictures appear in --out only when the script has drawn all of them.
  io::StagingDirectory staging(a.out);
  const auto name = "events_" + a.scene + ".json";
  const auto events = staging.path() / name;
  io::write_file_atomically(events, eval::event_log_json(gt, scenes, result, cfg, request));
  std::vector<std::string> script_args = {
      events.string(),         "--scene",    a.scene, "--out", staging.path().string(), "--trail",
      std::to_string(a.trail), "--shown-as", a.out};  // the message names --out, where publish() moves the
                                                      // pictures
  if (!a.cls.empty()) script_args.insert(script_args.end(), {"--class", a.cls});
  if (!a.frames.empty()) script_args.insert(script_args.end(), {"--frames", a.frames});
  run_python_script(script, script_args, "render --out " + a.out);
  staging.publish();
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
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores; at most 256)")
      ->check(thread_count());
  cmd->callback([args] { run_render(*args); });
}

}  // namespace scoretrack::app
