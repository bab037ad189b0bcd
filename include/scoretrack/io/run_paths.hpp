#pragma once
// The files and folders one run reads and writes, checked together before any work. An output that names
// another output of the run keeps only the bytes of whichever is written last, and an output that names an
// input replaces it: both are refused, as is a folder given where an input file is expected. Every
// command lists its paths here (tune, sweep and learn-update as well as track, fuse, eval, render,
// persist and simulate), so that one rule decides what "the same file" is.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace scoretrack::io {

enum class PathRole {
  input,              // a file the run reads
  config,             // a config file or a preset name: an input when it names an existing file
  output,             // a file the run writes (its folder must exist: check_output_file)
  output_new_folder,  // a file the run writes, creating its folder (check_output_file_in_new_folder)
  output_folder,      // a folder the run writes `names` into, created if missing (check_output_directory)
};

struct RunPath {
  std::string flag;            // as the user typed it: "--output"
  std::filesystem::path path;  // empty: the flag was not given, nothing is checked
  PathRole role = PathRole::input;
  // For output_folder: the files the run writes inside it, '*' and '?' as in the shell ("*.png").
  std::vector<std::string> names = {};
};

// Whether `a` and `b` name the same file: the same device and inode when both exist (a symlink or a
// hard link to the other), else the same absolute path once the existing part is resolved
// (std::filesystem::weakly_canonical).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// Every check of `paths` before any work, as ConfigError (exit 2), one line starting "COMMAND: " for a
// collision:
//   an input file that is a folder          "--results /tmp: is a folder, not a file"
//   an output that cannot be written        the check_output_* message of its role
//   two outputs naming the same file        "track: --write-training-pairs o1.json is also --output; ..."
//   an output naming an input               "track: --output det.json is the --detections input; ..."
//   an output among a folder's files        "eval: --events ev/metrics_summary.json is a file --output-dir
//                                            ev writes; ..."
//   an input among an output folder's files "eval: --output-dir ev writes over the --results input ..."
//   two output folders writing one name     "eval: --render-curves ev and --output-dir ev both write ..."
void check_run_paths(std::string_view command, const std::vector<RunPath>& paths);

}  // namespace scoretrack::io
