#include "scoretrack/core/presets.hpp"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/input_file.hpp"

namespace scoretrack {
namespace {

PresetKind kind_of(std::string_view name) {
  if (name.starts_with("ois")) return PresetKind::ois;
  if (name.starts_with("tracking_")) return PresetKind::eval;
  if (name.starts_with("sweep-")) return PresetKind::grid;
  return PresetKind::tracker;
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

}  // namespace

std::span<const Preset> builtin_presets() {
  // Built once from the constant table (views into it; nothing to destroy).
  static const std::vector<Preset> presets = [] {
    std::vector<Preset> out;
    for (const auto& f : detail::embedded_config_files()) out.push_back({f.name, kind_of(f.name), f.text});
    std::sort(out.begin(), out.end(), [](const Preset& a, const Preset& b) { return a.name < b.name; });
    return out;
  }();
  return presets;
}

const Preset* find_preset(std::string_view name, PresetKind kind) {
  for (const auto& p : builtin_presets()) {
    if (p.name == name && p.kind == kind) return &p;
  }
  return nullptr;
}

std::string preset_names(PresetKind kind) {
  std::string out;
  for (const auto& p : builtin_presets()) {
    if (p.kind != kind) continue;
    if (!out.empty()) out += ", ";
    out += p.name;
  }
  return out;
}

std::string_view preset_kind_name(PresetKind kind) {
  switch (kind) {
    case PresetKind::tracker:
      return "tracker";
    case PresetKind::ois:
      return "persist";
    case PresetKind::eval:
      return "eval";
    case PresetKind::grid:
      return "sweep grid";
  }
  return "tracker";
}

std::string preset_description(const Preset& preset) {
  if (preset.kind == PresetKind::eval) return "the nuScenes devkit's tracking evaluation config";
  if (preset.kind == PresetKind::grid) return "an example grid for sweep --grid-file";
  try {
    const auto j = nlohmann::json::parse(preset.text);
    if (const auto d = j.find("description"); d != j.end() && d->is_string())
      return one_line(d->get<std::string>());
  } catch (const nlohmann::json::exception&) {
  }
  return "";
}

ConfigText read_config_text(const std::string& name_or_path, PresetKind kind) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(name_or_path, ec);
  if (fs::is_regular_file(status)) {
    std::string text = read_input_file(name_or_path, InputFileKind::config);
    if (const Preset* p = find_preset(name_or_path, kind)) {
      // A file that cannot be a JSON config (e.g. the executable `scoretrack` in build/, the folder one
      // runs from) must not hide the preset, least of all a default one such as tune --base scoretrack.
      const auto first = text.find_first_not_of(" \t\r\n");
      if (first == std::string::npos || text[first] != '{') {
        return {std::string(p->text), "preset " + std::string(p->name), true,
                fmt::format("'{}' names both a file and a preset: the file {} is not a JSON config, the "
                            "preset is used",
                            excerpt(name_or_path, 512), fs::absolute(name_or_path, ec).string())};
      }
      return {std::move(text), name_or_path, false,
              fmt::format("'{}' names both a file and a preset: the file {} is read",
                          excerpt(name_or_path, 512), fs::absolute(name_or_path, ec).string())};
    }
    return {std::move(text), name_or_path, false, ""};
  }
  if (const Preset* p = find_preset(name_or_path, kind))
    return {std::string(p->text), "preset " + std::string(p->name), true, ""};
  const std::string known = concat("; the ", preset_kind_name(kind), " presets are ", preset_names(kind),
                                   " (scoretrack presets lists them)");
  if (fs::is_directory(status))
    throw ConfigError(concat(excerpt(name_or_path, 512), ": is a folder, not a file, and no preset", known));
  if (fs::exists(status))
    throw ConfigError(
        concat(excerpt(name_or_path, 512), ": not a regular file and not a preset name", known));
  throw ConfigError(concat(excerpt(name_or_path, 512), ": no such file and no such preset", known));
}

}  // namespace scoretrack
