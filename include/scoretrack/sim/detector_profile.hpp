#pragma once
// The detector `simulate` imitates: a named profile applied to the calibrated CenterPoint-like model, and
// optionally a user's own numbers (--detector-model FILE: JSON overrides of DetectorParams).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scoretrack/sim/model_params.hpp"

namespace scoretrack::sim {

// centerpoint: the calibrated model (unchanged); noisy: twice its position and velocity error;
// thresholded: only boxes scoring >= 0.6 kept, as mmdet3d-style exports do; camera: a camera-only 3-D
// detector (depth error of 4 % of the range, 1.5x the other position error, 4x the velocity error and
// 30 % of velocities missing, a fifth less recall, reaching three quarters as far).
std::vector<std::string> detector_profile_names();
// Throws ConfigError listing the profiles for an unknown name.
DetectorParams apply_detector_profile(DetectorParams base, std::string_view profile);

// A detector model file: {"profile": NAME (optional base), "<DetectorParams field>": number, ...,
// "per_class": {CLASS: {"max_recall": ..., "range50": ..., ...}}}. Unknown keys and out-of-range values
// are ConfigErrors naming the file and the key.
DetectorParams apply_detector_model_file(DetectorParams base, const std::filesystem::path& file);

}  // namespace scoretrack::sim
