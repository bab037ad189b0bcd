// `scoretrack simulate`: synthetic nuScenes tables, CenterPoint-style detections and frames_meta.json.
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/run_paths.hpp"
#include "scoretrack/persist/ois_simulation.hpp"
#include "scoretrack/sim/detector_profile.hpp"
#include "scoretrack/sim/simulate.hpp"

namespace scoretrack::app {

void add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<sim::SimulateOptions>();
  auto difficulty = std::make_shared<std::string>("nuscenes");
  auto ois = std::make_shared<bool>(false);
  auto ois_options = std::make_shared<persist::OisSimulationOptions>();
  auto* cmd =
      app.add_subcommand("simulate", "Write a synthetic nuScenes database, detections and frames_meta.json");
  cmd->add_option("--out", options->out_dir,
                  "Output directory (DIR/<version>/*.json, DIR/detections.json, ...)")
      ->required();
  // Unsigned options would take "-1" as 2^64 - 1: the checks refuse negative numbers instead. The largest
  // official split (train) has 700 scenes, --trainval 850; the chosen list's own size is checked by
  // simulate().
  auto* scenes =
      cmd->add_option("--scenes", options->scenes, "Number of scenes (named from the split's list, in order)")
          ->check(integer_in<std::size_t>(1, 850))
          ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Random seed; the same seed gives byte-identical files")
      ->check(integer_in<std::uint64_t>(0))
      ->capture_default_str();
  cmd->add_option("--version", options->version, "Database version directory")->capture_default_str();
  cmd->add_option("--split", options->split, "Official split whose scene names are used")
      ->capture_default_str();
  cmd->add_option("--boxes-per-sample", options->boxes_per_sample, "Maximum detections per sample")
      ->check(integer_in<std::size_t>(1))
      ->capture_default_str();
  cmd->add_option("--difficulty", *difficulty, "Model preset")
      ->check(CLI::IsMember({"easy", "nuscenes", "hard"}))
      ->capture_default_str();
  cmd->add_option("--detector", options->detector,
                  "Detector imitated: centerpoint (calibrated), noisy (2x position and velocity error), "
                  "thresholded (boxes scoring >= 0.6 only), camera (camera-only 3-D detector)")
      ->capture_default_str();
  cmd->add_option("--detector-model", options->detector_model,
                  "JSON overrides of the detector model (docs/simulator.md, \"Detector profiles\")");
  cmd->add_option("--samples-per-scene", options->samples_per_scene, "Key frames per scene")
      ->check(integer_in<std::size_t>(2))
      ->capture_default_str();
  cmd->add_flag("--camera-tracks", options->camera_tracks,
                "Also write OUT/camera_tracks.json: a CenterTrack-like camera tracker's output "
                "(docs/camera_tracker.md)");
  cmd->add_flag(
      "--trainval", options->trainval,
      "The full v1.0-trainval database: 700 train + 150 val scenes (--scenes N: the first N by "
      "name), all 12 sensors with sweeps and ego poses; detections and frames_meta.json for val only");
  cmd->add_flag("--ois", *ois,
                "Instead: write the Object Integrity Score experiment (OUT/ois_frames.json, "
                "OUT/ois_ground_truth.json) for `persist`");
  auto* noise = cmd->add_option("--centroid-noise-scale", ois_options->centroid_noise_scale,
                                "With --ois: multiplies the centroid noise (sigma 0.01 + 0.0015 z^2 m)")
                    ->capture_default_str();
  auto* drift = cmd->add_option("--odometry-drift", ois_options->odometry_drift,
                                "With --ois: sigma (m) per frame of the odometry's random-walk drift")
                    ->capture_default_str();
  cmd->callback([cmd, options, difficulty, ois, ois_options, noise, drift, scenes] {
    // No option is accepted and then ignored: a combination in which one has no effect is refused.
    if (*ois && (cmd->count("--detector") || cmd->count("--detector-model")))
      throw ConfigError("simulate: --detector and --detector-model shape the tracking detections, not --ois");
    // Checked before anything is written.
    (void)sim::apply_detector_profile({}, options->detector);
    if (!*ois && (noise->count() || drift->count()))
      throw ConfigError("simulate: --centroid-noise-scale and --odometry-drift need --ois");
    if (options->trainval) {
      if (*ois) throw ConfigError("simulate: --trainval and --ois are different outputs; choose one");
      if (cmd->count("--split"))
        throw ConfigError(
            "simulate: --trainval writes the train and val scenes of v1.0-trainval; --split has no effect "
            "with it");
      if (scenes->count() == 0) options->scenes = 0;  // all 850
    }
    if (*ois) {
      refuse_given(cmd,
                   {"--scenes", "--version", "--split", "--boxes-per-sample", "--difficulty",
                    "--samples-per-scene", "--camera-tracks"},
                   "with --ois (its options are --seed, --centroid-noise-scale and --odometry-drift)");
    }
    // A detector model kept in --out under a name simulate writes would be replaced by the run.
    io::check_run_paths("simulate", {{"--detector-model", options->detector_model, io::PathRole::input},
                                     {"--out",
                                      options->out_dir,
                                      io::PathRole::output_folder,
                                      {"detections.json", "frames_meta.json", "camera_tracks.json",
                                       "ois_frames.json", "ois_ground_truth.json"}}});
    // Read once its path has passed (a folder is named with its flag), still before anything is written.
    if (!options->detector_model.empty()) (void)sim::apply_detector_model_file({}, options->detector_model);
    if (*ois) {
      persist::validate(*ois_options);
      std::filesystem::create_directories(options->out_dir);
      persist::simulate_ois(options->out_dir, options->seed, *ois_options);
      spdlog::info("simulate --ois: wrote {}", options->out_dir.string());
      return;
    }
    options->difficulty = *sim::parse_difficulty(*difficulty);
    const auto start = std::chrono::steady_clock::now();
    const auto s = sim::simulate(*options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    spdlog::info(
        "simulate: {} scenes, {} samples, {} instances, {} annotations, {} detections ({} scenes); {:.1f} MB "
        "in {:.2f} s",
        s.scenes, s.samples, s.instances, s.annotations, s.detections, s.detected_scenes,
        s.bytes_written / 1e6, seconds);
  });
}

}  // namespace scoretrack::app
