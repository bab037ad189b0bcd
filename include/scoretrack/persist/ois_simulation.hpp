#pragma once
// `scoretrack simulate --ois`: the Object Integrity Score experiment of Choi et al. 2019 (a robot
// approaching objects, with a detector whose label drifts at close range). Implemented by the persist
// module; the simulate command only forwards to it.
#include <cstdint>
#include <filesystem>

namespace scoretrack::persist {

// Writes OUT/ois_frames.json (persist input) and OUT/ois_ground_truth.json (for persist --eval).
void simulate_ois(const std::filesystem::path& out_dir, std::uint64_t seed);

}  // namespace scoretrack::persist
