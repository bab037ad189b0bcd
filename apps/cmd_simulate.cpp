// `scoretrack simulate`: synthetic nuScenes tables, CenterPoint-style detections and frames_meta.json.
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/persist/ois_simulation.hpp"
#include "scoretrack/sim/simulate.hpp"

namespace scoretrack::app {

void add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<sim::SimulateOptions>();
  auto difficulty = std::make_shared<std::string>("nuscenes");
  auto ois = std::make_shared<bool>(false);
  auto* cmd =
      app.add_subcommand("simulate", "Write a synthetic nuScenes database, detections and frames_meta.json");
  cmd->add_option("--out", options->out_dir,
                  "Output directory (DIR/<version>/*.json, DIR/detections.json, ...)")
      ->required();
  // Unsigned options would take "-1" as 2^64 - 1: refuse negative numbers instead.
  cmd->add_option("--scenes", options->scenes, "Number of scenes (named from the split's list, in order)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Random seed; the same seed gives byte-identical files")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--version", options->version, "Database version directory")->capture_default_str();
  cmd->add_option("--split", options->split, "Official split whose scene names are used")
      ->capture_default_str();
  cmd->add_option("--boxes-per-sample", options->boxes_per_sample, "Maximum detections per sample")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--difficulty", *difficulty, "Model preset")
      ->check(CLI::IsMember({"easy", "nuscenes", "hard"}))
      ->capture_default_str();
  cmd->add_option("--samples-per-scene", options->samples_per_scene, "Key frames per scene")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--ois", *ois,
                "Instead: write the Object Integrity Score experiment (OUT/ois_frames.json, "
                "OUT/ois_ground_truth.json) for `persist`");
  cmd->callback([options, difficulty, ois] {
    io::check_output_directory(options->out_dir, "--out");
    if (*ois) {
      std::filesystem::create_directories(options->out_dir);
      persist::simulate_ois(options->out_dir, options->seed);
      spdlog::info("simulate --ois: wrote {}", options->out_dir.string());
      return;
    }
    options->difficulty = *sim::parse_difficulty(*difficulty);
    const auto start = std::chrono::steady_clock::now();
    const auto s = sim::simulate(*options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    spdlog::info(
        "simulate: {} scenes, {} samples, {} instances, {} annotations, {} detections; {:.1f} MB in {:.2f} s",
        s.scenes, s.samples, s.instances, s.annotations, s.detections, s.bytes_written / 1e6, seconds);
  });
}

}  // namespace scoretrack::app
