#pragma once
// The frame order a tracker runs in: samples grouped into scenes, in time order within each scene.
#include <filesystem>
#include <string>
#include <vector>

namespace scoretrack::io {

struct Frame {
  std::string token;
  double timestamp = 0.0;  // seconds (DB microseconds x 1e-6, as CenterPoint's frames_meta.json)
  bool first = false;      // first sample of its scene: the tracker resets here
};

// CenterPoint's frames_meta.json: {"frames": [{"token", "timestamp", "first"}]}. Validates types, unique
// tokens, a first frame at the start, and strictly increasing timestamps inside a scene.
std::vector<Frame> read_frames_meta(const std::filesystem::path& path);

// Which scenes of a list must exist in the database: all (an explicit --scenes list), or those present
// (a split: like the devkit and CenterPoint, a split selects the database's scenes whose names it lists).
enum class SceneSelection { all_required, present_only };

// Frame order from the nuScenes tables of DATAROOT/VERSION (scene.json, sample.json): for each selected
// scene (in the order given), its samples from first_sample_token along `next`.
std::vector<Frame> frames_from_tables(const std::filesystem::path& dataroot, const std::string& version,
                                      const std::vector<std::string>& scene_names,
                                      SceneSelection selection = SceneSelection::all_required);

// Where `track` takes its frame order from: a frames_meta.json, or the tables of DATAROOT/VERSION with a
// split (the database's scenes it lists) or an explicit scene list (all must exist).
struct FrameSource {
  std::string frames;  // frames_meta.json
  std::string dataroot;
  std::string version = "v1.0-trainval";
  std::string split;
  std::vector<std::string> scenes;
};

// The frames of `source`; ConfigError (naming the CLI flags) when it gives none or contradictory choices.
std::vector<Frame> resolve_frames(const FrameSource& source);

// The checks read_frames_meta applies, for frame lists from any source; throws InputError naming `source`.
void validate_frames(const std::vector<Frame>& frames, const std::string& source);

}  // namespace scoretrack::io
