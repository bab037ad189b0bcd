#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "fusion_options.hpp"
#include "progress.hpp"
#include "run_flags.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/eval/cbmot_ground_truth.hpp"
#include "scoretrack/fusion/fusion_runner.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/io/run_paths.hpp"
#include "scoretrack/tracking/track_file.hpp"
#include "scoretrack/tracking/training_pairs.hpp"

namespace scoretrack::app {
namespace {

struct TrackArgs {
  std::string detections, config, output;
  FrameOrderFlags frame_order;
  std::vector<std::string> sets, max_distance, meta;
  std::string lifecycle, score_update, score_model, decay, max_age, min_hits, activation, deletion, detection,
      association, backprojection, classes, output_classes, max_boxes;
  bool sort_by_score = false, ignore_extra = false, dump_config = false;
  std::string fuse;            // camera tracklets for the fusion stage
  std::string training_pairs;  // CBMOT's train_data_2input.json to write
  unsigned threads = 0;
  FusionFlags fusion;
};

tracking::TrackerConfig effective_config(const TrackArgs& a) {
  tracking::TrackerConfig c;
  if (!a.config.empty()) c = tracking::load_config(a.config);  // a preset name or a file
  const std::pair<const char*, const std::string*> flags[] = {{"lifecycle", &a.lifecycle},
                                                              {"score_model", &a.score_model},
                                                              {"score_update", &a.score_update},
                                                              {"decay", &a.decay},
                                                              {"max_age", &a.max_age},
                                                              {"min_hits", &a.min_hits},
                                                              {"activation_threshold", &a.activation},
                                                              {"deletion_threshold", &a.deletion},
                                                              {"detection_threshold", &a.detection},
                                                              {"association", &a.association},
                                                              {"backprojection", &a.backprojection},
                                                              {"tracked_classes", &a.classes},
                                                              {"output_classes", &a.output_classes},
                                                              {"max_boxes_per_sample", &a.max_boxes}};
  for (const auto& [name, value] : flags) {
    if (!value->empty()) tracking::set_parameter(c, name, *value);
  }
  if (a.sort_by_score) c.sort_by_score = true;
  for (const auto& kv : a.max_distance) {
    const auto [cls, metres] = key_value(kv, "--max-distance");
    tracking::set_parameter(c, "max_distance." + cls, metres);
  }
  for (const auto& kv : a.sets) {
    const auto [name, value] = key_value(kv, "--set");
    if (name == "preset") {
      throw ConfigError("--set preset=" + excerpt(value) +
                        " would discard the other settings; use --config " + excerpt(value));
    }
    tracking::set_parameter(c, name, value);
  }
  a.fusion.apply(c);
  if (!a.fuse.empty() && !c.fusion) c.fusion = tracking::FusionConfig{};  // main.py's defaults
  check_assembled_config(a.config, [&] { tracking::validate_runnable(c); });
  return c;
}

void run_track_and_fuse(const TrackArgs& a, const tracking::TrackerConfig& config,
                        const std::vector<io::Frame>& frames, const tracking::TrackRunOptions& track_options,
                        std::chrono::steady_clock::time_point t0) {
  fusion::FusionRunOptions options;
  options.ignore_extra_samples = track_options.ignore_extra_samples;
  options.meta_overrides = track_options.meta_overrides;
  options.progress = track_options.progress;
  const auto stats =
      fusion::track_and_fuse_file(config, *config.fusion, a.detections, a.fuse, frames, a.output, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats.tracking.frames_without_detections) {
    spdlog::warn("{} of {} frames have no detections in {}; tracked as empty frames",
                 stats.tracking.frames_without_detections, stats.tracking.frames, a.detections);
  }
  if (stats.extra_samples + stats.second_extra_samples)
    spdlog::warn("{} samples not in the frame list were skipped",
                 stats.extra_samples + stats.second_extra_samples);
  if (stats.fusion.boxes_dropped_over_limit) {
    spdlog::warn("{} boxes dropped in {} samples over the limit of {} boxes per sample",
                 stats.fusion.boxes_dropped_over_limit, stats.fusion.samples_over_limit,
                 config.max_boxes_per_sample);
  }
  spdlog::info(
      "tracked and fused {} frames in {} scenes ({}): {} detections and {} camera boxes in, {} boxes in {} "
      "tracks out -> {} ({:.2f} s)",
      stats.tracking.frames, stats.tracking.scenes, tracking::method_name(config.fusion->method),
      stats.tracking.detections_read, stats.fusion.second_boxes_read, stats.fusion.boxes_written,
      stats.fusion.tracks, a.output, seconds);
}

void run_track(const TrackArgs& a, const CLI::App* cmd) {
  const auto config = effective_config(a);
  if (a.dump_config) {
    // Without --output only the config is printed: what the run would read is ignored.
    if (a.output.empty()) {
      refuse_given(cmd,
                   {"--detections", "--frames", "--dataroot", "--version", "--split", "--scenes", "--meta",
                    "--ignore-extra-samples", "--fuse", "--write-training-pairs", "--threads"},
                   "with --dump-config and no --output (which only prints the config)");
    }
    std::cout << tracking::to_json(config).dump(2) << "\n";
    if (a.output.empty()) return;
  }
  if (a.detections.empty() || a.output.empty()) throw ConfigError("track needs --detections and --output");
  if (!a.training_pairs.empty()) {
    if (a.frame_order.dataroot.empty())
      throw ConfigError("--write-training-pairs needs --dataroot (the ground truth)");
    if (!a.fuse.empty())
      throw ConfigError("--write-training-pairs tracks without --fuse (pairs of the lidar tracker)");
    if (config.tracker != tracking::TrackerKind::point || !config.per_class.empty() ||
        config.association != tracking::AssociationMethod::greedy)
      throw ConfigError(
          "--write-training-pairs needs the point tracker with greedy association and no per_class");
  }
  io::check_run_paths("track", {{"--detections", a.detections, io::PathRole::input},
                                {"--frames", a.frame_order.frames, io::PathRole::input},
                                {"--config", a.config, io::PathRole::config},
                                {a.score_model.empty() ? "--config score_model" : "--score-model",
                                 config.score_model, io::PathRole::input},
                                {"--fuse", a.fuse, io::PathRole::input},
                                {"--output", a.output, io::PathRole::output},
                                {"--write-training-pairs", a.training_pairs, io::PathRole::output}});
  for (std::size_t i = 0; i < kNumDetectionClasses && !a.output_classes.empty(); ++i) {
    const auto cls = static_cast<ObjectClass>(i);
    if (config.output_classes.contains(cls) && !config.tracked_classes.contains(cls)) {
      spdlog::warn("output class {} is not among the tracked classes: no {} boxes will be written",
                   class_name(cls), class_name(cls));
    }
  }
  if (config.max_boxes_per_sample > 500) {
    spdlog::warn(
        "max_boxes_per_sample {} is above the nuScenes limit of 500: the devkit will refuse the output",
        config.max_boxes_per_sample);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<io::Frame> frames = a.frame_order.resolve("track");

  tracking::TrackRunOptions options;
  options.ignore_extra_samples = a.ignore_extra;
  options.threads = a.threads;
  options.meta_overrides = meta_overrides(a.meta);
  Progress progress("tracking");
  options.progress = [&](std::size_t done, std::size_t total) { progress.update(done, total); };
  if (!a.fuse.empty()) {
    run_track_and_fuse(a, config, frames, options, t0);
    return;
  }
  if (config.fusion) {
    throw ConfigError("the config has a \"fusion\" stage: give the camera tracklets with --fuse CAMERA.json");
  }
  // CBMOT's training pairs: the tracker's matches of each frame against main.py's ground truth.
  std::unordered_map<std::string, std::vector<eval::CbmotGtBox>> truth;
  std::vector<tracking::TrainingPair> pairs;
  if (!a.training_pairs.empty()) {
    std::vector<std::string> tokens;
    for (const auto& f : frames) tokens.push_back(f.token);
    truth = eval::load_cbmot_training_ground_truth(a.frame_order.dataroot, a.frame_order.version, tokens);
    options.on_matches = [&](const io::Frame& frame, std::span<const tracking::MatchRecord> matches) {
      if (!matches.empty())
        tracking::append_training_pairs(matches, truth.at(frame.token), config.max_distance, pairs);
    };
  }
  const auto stats = tracking::track_file(config, a.detections, frames, a.output, options);
  if (!a.training_pairs.empty()) {
    io::write_file_atomically(a.training_pairs, tracking::training_pairs_json(pairs));
    std::size_t positive = 0;
    for (const auto& p : pairs) positive += p.positive ? 1 : 0;
    spdlog::info("wrote {} training pairs ({} positive) -> {}", pairs.size(), positive, a.training_pairs);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  tracking::report_track_stats(stats, config, a.detections);
  spdlog::info("tracked {} frames in {} scenes: {} detections in, {} boxes in {} tracks out -> {} ({:.2f} s)",
               stats.frames, stats.scenes, stats.detections_read, stats.boxes_written, stats.tracks, a.output,
               seconds);
}

}  // namespace

void add_track_command(CLI::App& app) {
  auto args = std::make_shared<TrackArgs>();
  auto* cmd = app.add_subcommand("track",
                                 "Track detections (CenterPoint format) into a nuScenes tracking submission");
  cmd->add_option("--detections", args->detections, "Detection submission JSON (CenterPoint output)");
  args->frame_order.add_to(cmd, "Split name (train, val, test, mini_train, mini_val, or splits.json)");
  cmd->add_option("--config", args->config, "Tracker config JSON (configs/*.json) or preset name");
  cmd->add_option("--output", args->output, "Tracking submission JSON to write");
  cmd->add_option("--lifecycle", args->lifecycle, "count | score");
  cmd->add_option("--score-update", args->score_update, "mul | parallel | add | max | learned");
  cmd->add_option("--score-model", args->score_model,
                  "The network of --score-update learned (a JSON score model, docs/learned_update.md)");
  cmd->add_option("--decay", args->decay, "Score decay per frame (score lifecycle)");
  cmd->add_option("--max-age", args->max_age, "Frames a tracklet may age (1 = matched this frame)");
  cmd->add_option("--min-hits", args->min_hits, "Consecutive matches before a tracklet is written");
  cmd->add_option("--activation-threshold", args->activation,
                  "Coasting tracklets above it are written (none = never)");
  cmd->add_option("--deletion-threshold", args->deletion,
                  "Tracklets at or below it after a miss are deleted (none = never)");
  cmd->add_option("--detection-threshold", args->detection, "Newborns above it are written (none = all)");
  cmd->add_option("--association", args->association, "greedy | hungarian");
  cmd->add_option("--backprojection", args->backprojection,
                  "centerpoint | cbmot (float rounding of the motion step)");
  cmd->add_option("--classes", args->classes, "Comma-separated classes to track");
  cmd->add_option("--output-classes", args->output_classes, "Comma-separated classes to write");
  cmd->add_option("--max-boxes-per-sample", args->max_boxes, "Highest-scoring boxes kept per sample");
  cmd->add_option("--max-distance", args->max_distance, "Per-class gate, CLASS=METRES (repeatable)");
  cmd->add_option("--set", args->sets, "Any config parameter, NAME=VALUE (repeatable)");
  cmd->add_option("--meta", args->meta, "Override a meta flag of the output, KEY=true|false (repeatable)");
  cmd->add_flag("--sort-by-score", args->sort_by_score,
                "Serve detections by descending score, not input order");
  cmd->add_flag("--ignore-extra-samples", args->ignore_extra,
                "Skip detections of samples not in the frame list");
  cmd->add_flag("--dump-config", args->dump_config, "Print the effective config as JSON");
  cmd->add_option("--fuse", args->fuse, "Camera tracklets (a tracking submission) to fuse with the tracks");
  cmd->add_option(
      "--write-training-pairs", args->training_pairs,
      "Also write CBMOT's training pairs of the learned update (train_data_2input.json; needs --dataroot)");
  auto* threads =
      cmd->add_option("--threads", args->threads,
                      "Scenes tracked at once (0 = one per core; at most 256, and no more than scenes); "
                      "the output does not depend on it")
          ->check(thread_count());
  // Fusion and the training pairs follow the frames one by one.
  threads->excludes("--fuse")->excludes("--write-training-pairs");
  args->fusion.add_to(cmd);
  cmd->callback([args, cmd] { run_track(*args, cmd); });
}

}  // namespace scoretrack::app
