#pragma once
// What a sweep's rows were computed from, recorded in its folder (inputs.json) so that a resume or a
// merge never mixes rows of other detections, ground truth or evaluation config: rows are matched by
// tracker config only, so rows of other inputs would otherwise be taken as done.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scoretrack/sweep/sweep_inputs.hpp"

namespace scoretrack::sweep {

inline constexpr const char* kInputsFile = "inputs.json";

// The detections file (canonical path, size, mtime and a hash of its first and last MB), dataroot, version,
// split, scenes, the evaluation config as read (default: tracking_nips_2019) and the camera file as the
// detections. Reads at most 2 MB of each file; throws InputError for a missing file, ConfigError for a bad
// --eval-config.
nlohmann::ordered_json input_fingerprint(const SweepInputRequest& request);

// DIR/inputs.json; nullopt when the folder has none (a folder of an older scoretrack, or a new one).
std::optional<nlohmann::ordered_json> read_input_fingerprint(const std::filesystem::path& dir);

void write_input_fingerprint(const std::filesystem::path& dir, const nlohmann::ordered_json& fingerprint);

// The entries that differ ("detections.size, eval_config"), empty when the two are the same.
std::string fingerprint_differences(const nlohmann::ordered_json& recorded,
                                    const nlohmann::ordered_json& now);

// Before a sweep resumes into `dir`: a ConfigError (exit 2) when the folder's rows were made from other
// inputs (naming what differs), or when it has rows but no inputs.json (a folder of an older scoretrack:
// its rows cannot be told from rows of other inputs).
void check_resume_inputs(const std::filesystem::path& dir,
                         const std::optional<nlohmann::ordered_json>& recorded,
                         const nlohmann::ordered_json& now, bool has_rows);

// Before `sweep merge`: every folder's inputs.json, all the same; a ConfigError naming the folder that has
// none or whose inputs differ from the first folder's. Returns the common fingerprint.
nlohmann::ordered_json check_merge_inputs(const std::vector<std::string>& dirs);

}  // namespace scoretrack::sweep
