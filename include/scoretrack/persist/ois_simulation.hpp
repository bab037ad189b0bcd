#pragma once
// `scoretrack simulate --ois`: the Object Integrity Score experiment of Choi et al. 2019 (a robot
// approaching objects, with a detector whose label drifts at close range). Implemented by the persist
// module; the simulate command only forwards to it.
#include <cstdint>
#include <filesystem>

namespace scoretrack::persist {

// Sensor knobs for a noisier variant; the defaults give the documented model (and the same bytes as before
// the knobs existed).
struct OisSimulationOptions {
  double centroid_noise_scale = 1.0;  // multiplies the centroid noise sigma 0.01 + 0.0015 z^2 m; [0, 100]
  double odometry_drift = 0.002;  // m per frame: sigma of the random walk of the reported position; [0, 1]
};

// Throws ConfigError naming the knob when a value is out of range.
void validate(const OisSimulationOptions& options);

// Writes OUT/ois_frames.json (persist input) and OUT/ois_ground_truth.json (for persist --eval).
void simulate_ois(const std::filesystem::path& out_dir, std::uint64_t seed,
                  const OisSimulationOptions& options = {});

}  // namespace scoretrack::persist
