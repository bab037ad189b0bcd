#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "fusion_options.hpp"
#include "progress.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/fusion/fusion_runner.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/io/splits.hpp"

namespace scoretrack::app {
namespace {

struct FuseArgs {
  std::string tracks, with, frames, dataroot, version = "v1.0-trainval", split, scenes, config, output;
  std::vector<std::string> sets, meta;
  std::string output_classes, max_boxes;
  bool ignore_extra = false, dump_config = false;
  FusionFlags fusion;
};

std::vector<std::string> comma_list(const std::string& s) {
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

tracking::TrackerConfig fuse_config(const FuseArgs& a) {
  tracking::TrackerConfig c;
  if (!a.config.empty()) {
    if (auto p = tracking::preset(a.config))
      c = *p;
    else
      c = tracking::load_config_file(a.config);
  }
  if (!c.fusion) {
    // Two finished tracking submissions: main.py's fusion defaults, the second file's own ids kept.
    c.fusion = fusion::FusionConfig{};
    c.fusion->relink = fusion::Relinking::none;
  }
  if (!a.output_classes.empty()) tracking::set_parameter(c, "output_classes", a.output_classes);
  if (!a.max_boxes.empty()) tracking::set_parameter(c, "max_boxes_per_sample", a.max_boxes);
  for (const auto& kv : a.sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--set expects KEY=VALUE, got " + in_quotes(kv));
    const std::string name = kv.substr(0, eq);
    if (!name.starts_with("fusion.") && name != "output_classes" && name != "max_boxes_per_sample")
      throw ConfigError("fuse --set " + excerpt(name) +
                        ": only fusion.*, output_classes and max_boxes_per_sample apply");
    tracking::set_parameter(c, name, kv.substr(eq + 1));
  }
  a.fusion.apply(c);
  tracking::validate(c);
  return c;
}

void run_fuse(const FuseArgs& a) {
  const auto config = fuse_config(a);
  if (a.dump_config) {
    nlohmann::json j;
    j["output_classes"] = tracking::to_json(config)["output_classes"];
    j["max_boxes_per_sample"] = config.max_boxes_per_sample;
    j["fusion"] = fusion::to_json(*config.fusion);
    std::cout << j.dump(2) << "\n";
    if (a.output.empty()) return;
  }
  if (a.tracks.empty() || a.with.empty() || a.output.empty())
    throw ConfigError("fuse needs --tracks, --with and --output");
  io::check_output_file(a.output, "--output");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<io::Frame> frames;
  if (!a.frames.empty()) {
    if (!a.dataroot.empty()) throw ConfigError("give either --frames or --dataroot, not both");
    if (!a.scenes.empty() || !a.split.empty())
      throw ConfigError("--split and --scenes select scenes from the tables (--dataroot)");
    frames = io::read_frames_meta(a.frames);
  } else if (!a.dataroot.empty()) {
    if (!a.scenes.empty() && !a.split.empty()) throw ConfigError("give either --split or --scenes, not both");
    if (!a.scenes.empty()) {
      frames = io::frames_from_tables(a.dataroot, a.version, comma_list(a.scenes),
                                      io::SceneSelection::all_required);
    } else if (!a.split.empty()) {
      frames = io::frames_from_tables(a.dataroot, a.version,
                                      io::resolve_split(a.split, a.version, a.dataroot + "/" + a.version),
                                      io::SceneSelection::present_only);
    } else {
      throw ConfigError("--dataroot needs --split or --scenes");
    }
  } else {
    throw ConfigError("fuse needs a frame order: --frames FILE or --dataroot DIR --split S");
  }
  fusion::FusionRunOptions options;
  options.ignore_extra_samples = a.ignore_extra;
  options.output_classes = config.output_classes;
  options.max_boxes_per_sample = static_cast<std::size_t>(config.max_boxes_per_sample);
  for (const auto& kv : a.meta) {
    const auto eq = kv.find('=');
    const std::string key = kv.substr(0, eq), value = eq == std::string::npos ? "" : kv.substr(eq + 1);
    if (key != "use_camera" && key != "use_lidar" && key != "use_radar" && key != "use_map" &&
        key != "use_external")
      throw ConfigError("--meta " + excerpt(key) + ": not a nuScenes meta key");
    if (value != "true" && value != "false")
      throw ConfigError("--meta " + excerpt(key) + " expects true or false");
    options.meta_overrides[key] = value == "true";
  }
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
               fusion::method_name(config.fusion->method), stats.fusion.boxes_written, stats.fusion.tracks,
               a.output, seconds);
}

}  // namespace

void add_fuse_command(CLI::App& app) {
  auto args = std::make_shared<FuseArgs>();
  auto* cmd = app.add_subcommand("fuse", "Fuse two tracking submissions frame by frame (CBMOT late fusion)");
  cmd->add_option("--tracks", args->tracks, "First source: a tracking submission (e.g. lidar tracks)");
  cmd->add_option("--with", args->with, "Second source: a tracking submission (e.g. camera tracks)");
  cmd->add_option("--frames", args->frames, "CenterPoint frames_meta.json giving the frame order");
  cmd->add_option("--dataroot", args->dataroot, "nuScenes root (frame order from the tables)");
  cmd->add_option("--version", args->version, "Database version folder")->capture_default_str();
  cmd->add_option("--split", args->split, "Split name");
  cmd->add_option("--scenes", args->scenes, "Comma-separated scene names instead of --split");
  cmd->add_option("--config", args->config, "Config JSON or preset whose \"fusion\" object is used");
  cmd->add_option("--output", args->output, "Tracking submission JSON to write");
  cmd->add_option("--output-classes", args->output_classes, "Comma-separated classes to write");
  cmd->add_option("--max-boxes-per-sample", args->max_boxes, "Highest-scoring boxes kept per sample");
  cmd->add_option("--set", args->sets, "fusion.NAME=VALUE (repeatable)");
  cmd->add_option("--meta", args->meta, "Override a meta flag of the output, KEY=true|false (repeatable)");
  cmd->add_flag("--ignore-extra-samples", args->ignore_extra, "Skip samples not in the frame list");
  cmd->add_flag("--dump-config", args->dump_config, "Print the effective fusion config as JSON");
  args->fusion.add_to(cmd);
  cmd->callback([args] { run_fuse(*args); });
}

}  // namespace scoretrack::app
