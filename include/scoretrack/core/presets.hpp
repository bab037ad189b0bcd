#pragma once
// The presets: every file of configs/, embedded at build time (cmake/embed_presets.cmake), so that a
// config is taken by name from any folder and by an installed binary. A name is the preset unless a
// regular file of that path exists; a folder of that name is never a config.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace scoretrack {

// What a preset configures; its file name says which (ois* persist, tracking_* eval, sweep-* grids, the
// rest trackers).
enum class PresetKind { tracker, ois, eval, grid };

struct Preset {
  std::string_view name;  // the file stem: "scoretrack" for configs/scoretrack.json
  PresetKind kind;
  std::string_view text;  // the file's bytes
};

std::span<const Preset> builtin_presets();  // sorted by name
// The preset of that name and kind, or nullptr.
const Preset* find_preset(std::string_view name, PresetKind kind);
// "centerpoint, cbmot-count, ...": the names of one kind, for error messages.
std::string preset_names(PresetKind kind);
std::string_view preset_kind_name(PresetKind kind);  // "tracker", "persist", "eval", "sweep grid"
// The one-line description: the file's "description" key, or a fixed line for formats without one.
std::string preset_description(const Preset& preset);

// The text a config argument names: the regular file at that path, else the preset of that name.
struct ConfigText {
  std::string text;
  std::string source;  // the path, or "preset NAME": how messages name it
  bool builtin = false;
  // Set when the name is both a regular file and a preset: which one was taken. The loader logs it.
  std::string warning;
};
// ConfigError naming the argument when it is neither (listing the presets of `kind`) or unreadable.
ConfigText read_config_text(const std::string& name_or_path, PresetKind kind);

namespace detail {
struct EmbeddedFile {
  std::string_view name;
  std::string_view text;
};
std::span<const EmbeddedFile> embedded_config_files();  // generated
}  // namespace detail

}  // namespace scoretrack
