#pragma once
// The official nuScenes scene splits (devkit utils/splits.py), built in so no Python is needed.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace scoretrack::io {

// Scene names of an official split (train, val, test, mini_train, mini_val, train_detect, train_track),
// or nullopt for any other name.
std::optional<std::vector<std::string>> official_split_scenes(std::string_view split);

// The suffix the devkit requires of the database version for an official split ("trainval", "mini",
// "test"); nullopt for a custom split.
std::optional<std::string_view> split_version_suffix(std::string_view split);

// Scenes of `split` for the database in `version_dir` (DATAROOT/VERSION): an official split (version
// suffix checked), otherwise a custom split from version_dir/splits.json. Throws ConfigError.
std::vector<std::string> resolve_split(std::string_view split, std::string_view version,
                                       const std::string& version_dir);

}  // namespace scoretrack::io
