#pragma once
// What `track` and `fuse` read from the command line alike: the frame order (--frames, or --dataroot with
// --split or --scenes), the output's --meta flags, comma lists and KEY=VALUE pairs.
#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/tracking/track_runner.hpp"

namespace scoretrack::app {

inline std::vector<std::string> comma_list(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto comma = s.find(',', start);
    auto item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(std::move(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

inline std::pair<std::string, std::string> key_value(const std::string& s, const char* flag) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(std::string(flag) + " expects KEY=VALUE, got '" + excerpt(s) + "'");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

// --meta KEY=true|false, each a nuScenes meta key.
inline std::map<std::string, bool> meta_overrides(const std::vector<std::string>& meta) {
  std::map<std::string, bool> out;
  for (const auto& kv : meta) {
    const auto [key, value] = key_value(kv, "--meta");
    tracking::check_meta_key(key, "--meta ");
    if (value != "true" && value != "false")
      throw ConfigError("--meta " + excerpt(key) + " expects true or false");
    out[key] = value == "true";
  }
  return out;
}

struct FrameOrderFlags {
  std::string frames, dataroot, version = "v1.0-trainval", split, scenes;

  void add_to(CLI::App* cmd, const std::string& split_help) {
    auto* file = cmd->add_option("--frames", frames, "CenterPoint frames_meta.json giving the frame order");
    cmd->add_option("--dataroot", dataroot, "nuScenes root (frame order from the tables)");
    // The version names a folder of the tables: with --frames no table is read.
    file->excludes(cmd->add_option("--version", version, "Database version folder")->capture_default_str());
    cmd->add_option("--split", split, split_help);
    cmd->add_option("--scenes", scenes, "Comma-separated scene names instead of --split");
  }

  // The frames; ConfigError naming `command` when no frame order is given.
  std::vector<io::Frame> resolve(const std::string& command) const {
    if (frames.empty() && dataroot.empty())
      throw ConfigError(command + " needs a frame order: --frames FILE or --dataroot DIR --split S");
    return io::resolve_frames({.frames = frames,
                               .dataroot = dataroot,
                               .version = version,
                               .split = split,
                               .scenes = comma_list(scenes)});
  }
};

}  // namespace scoretrack::app
