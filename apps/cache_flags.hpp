#pragma once
// The ground-truth cache's flags, shared by `eval`, `sweep` and `tune`: --no-cache, or --cache-dir DIR.
// The two exclude each other: a cache folder given with --no-cache would be ignored.
#include <CLI/CLI.hpp>
#include <string>

#include "scoretrack/eval/gt_cache.hpp"

namespace scoretrack::app {

struct GtCacheFlags {
  bool no_cache = false;
  std::string cache_dir;

  void add_to(CLI::App* cmd, const std::string& dir_help) {
    auto* off =
        cmd->add_flag("--no-cache", no_cache, "Read the tables even if the ground-truth cache has them");
    auto* dir = cmd->add_option("--cache-dir", cache_dir, dir_help);
    off->excludes(dir);
  }

  // A folder asked for explicitly caches every database; the default one only those of 32 MB of tables.
  eval::GtCacheOptions options() const {
    eval::GtCacheOptions o;
    o.enabled = !no_cache;
    if (!cache_dir.empty()) {
      o.dir = cache_dir;
      o.min_table_bytes = 0;
    }
    return o;
  }
};

}  // namespace scoretrack::app
