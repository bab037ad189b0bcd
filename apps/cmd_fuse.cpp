#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "fusion_options.hpp"
#include "progress.hpp"
#include "run_flags.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/fusion/fusion_runner.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/io/run_paths.hpp"

namespace scoretrack::app {
namespace {

struct FuseArgs {
  std::string tracks, with, config, output;
  FrameOrderFlags frame_order;
  std::vector<std::string> sets, meta;
  std::string output_classes, max_boxes;
  bool ignore_extra = false, dump_config = false;
  FusionFlags fusion;
};

tracking::TrackerConfig fuse_config(const FuseArgs& a) {
  tracking::TrackerConfig c;
  if (!a.config.empty()) c = tracking::load_config(a.config);  // a file, or else a preset name
  // fuse reads nothing but the fusion stage of --config: one without it (a typo of cbmot-fusion, a
  // tracker config) would silently run the defaults instead.
  if (!a.config.empty() && !c.fusion)
    throw ConfigError("fuse --config " + excerpt(a.config) +
                      ": the config has no \"fusion\" object (leave --config out for the fusion defaults)");
  if (!c.fusion) {
    // Two finished tracking submissions: main.py's fusion defaults, the second file's own ids kept.
    c.fusion = tracking::FusionConfig{};
    c.fusion->relink = tracking::Relinking::none;
  }
  if (!a.output_classes.empty()) tracking::set_parameter(c, "output_classes", a.output_classes);
  if (!a.max_boxes.empty()) tracking::set_parameter(c, "max_boxes_per_sample", a.max_boxes);
  for (const auto& kv : a.sets) {
    const auto [name, value] = key_value(kv, "--set");
    if (!name.starts_with("fusion.") && name != "output_classes" && name != "max_boxes_per_sample")
      throw ConfigError("fuse --set " + excerpt(name) +
                        ": only fusion.*, output_classes and max_boxes_per_sample apply");
    tracking::set_parameter(c, name, value);
  }
  a.fusion.apply(c);
  check_assembled_config(a.config, [&] { tracking::validate(c); });
  return c;
}

void run_fuse(const FuseArgs& a, const CLI::App* cmd) {
  const auto config = fuse_config(a);
  if (a.dump_config) {
    nlohmann::json j;
    j["output_classes"] = tracking::to_json(config)["output_classes"];
    j["max_boxes_per_sample"] = config.max_boxes_per_sample;
    j["fusion"] = tracking::to_json(*config.fusion);
    // Without --output only the config is printed: what the run would read is ignored.
    if (a.output.empty()) {
      refuse_given(cmd,
                   {"--tracks", "--with", "--frames", "--dataroot", "--version", "--split", "--scenes",
                    "--meta", "--ignore-extra-samples"},
                   "with --dump-config and no --output (which only prints the config)");
    }
    std::cout << j.dump(2) << "\n";
    if (a.output.empty()) return;
  }
  if (a.tracks.empty() || a.with.empty() || a.output.empty())
    throw ConfigError("fuse needs --tracks, --with and --output");
  io::check_run_paths("fuse", {{"--tracks", a.tracks, io::PathRole::input},
                               {"--with", a.with, io::PathRole::input},
                               {"--frames", a.frame_order.frames, io::PathRole::input},
                               {"--config", a.config, io::PathRole::config},
                               {"--output", a.output, io::PathRole::output}});
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<io::Frame> frames = a.frame_order.resolve("fuse");
  fusion::FusionRunOptions options;
  options.ignore_extra_samples = a.ignore_extra;
  options.output_classes = config.output_classes;
  options.max_boxes_per_sample = static_cast<std::size_t>(config.max_boxes_per_sample);
  options.meta_overrides = meta_overrides(a.meta);
  Progress progress("fusing");
  options.progress = [&](std::size_t done, std::size_t total) { progress.update(done, total); };
  const auto stats = fusion::fuse_files(*config.fusion, a.tracks, a.with, frames, a.output, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats.first_missing_samples)
    spdlog::warn("{} samples of the frame list have no boxes in {}", stats.first_missing_samples, a.tracks);
  if (stats.extra_samples + stats.second_extra_samples)
    spdlog::warn("{} samples not in the frame list were skipped",
                 stats.extra_samples + stats.second_extra_samples);
  if (stats.fusion.boxes_dropped_over_limit)
    spdlog::warn("{} boxes dropped in {} samples over the limit of {} boxes per sample",
                 stats.fusion.boxes_dropped_over_limit, stats.fusion.samples_over_limit,
                 config.max_boxes_per_sample);
  spdlog::info("fused {} frames ({}): {} boxes in {} tracks -> {} ({:.2f} s)", stats.fusion.frames,
               tracking::method_name(config.fusion->method), stats.fusion.boxes_written, stats.fusion.tracks,
               a.output, seconds);
}

}  // namespace

void add_fuse_command(CLI::App& app) {
  auto args = std::make_shared<FuseArgs>();
  auto* cmd = app.add_subcommand("fuse", "Fuse two tracking submissions frame by frame (CBMOT late fusion)");
  cmd->add_option("--tracks", args->tracks, "First source: a tracking submission (e.g. lidar tracks)");
  cmd->add_option("--with", args->with, "Second source: a tracking submission (e.g. camera tracks)");
  args->frame_order.add_to(cmd, "Split name");
  cmd->add_option("--config", args->config, "Config JSON or preset whose \"fusion\" object is used");
  cmd->add_option("--output", args->output, "Tracking submission JSON to write");
  cmd->add_option("--output-classes", args->output_classes, "Comma-separated classes to write");
  cmd->add_option("--max-boxes-per-sample", args->max_boxes, "Highest-scoring boxes kept per sample");
  cmd->add_option("--set", args->sets, "fusion.NAME=VALUE (repeatable)");
  cmd->add_option("--meta", args->meta, "Override a meta flag of the output, KEY=true|false (repeatable)");
  cmd->add_flag("--ignore-extra-samples", args->ignore_extra, "Skip samples not in the frame list");
  cmd->add_flag("--dump-config", args->dump_config, "Print the effective fusion config as JSON");
  args->fusion.add_to(cmd);
  cmd->callback([args, cmd] { run_fuse(*args, cmd); });
}

}  // namespace scoretrack::app
