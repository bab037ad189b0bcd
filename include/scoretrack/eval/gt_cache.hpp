#pragma once
// A cache of loaded ground truth, so that evaluating another submission against the same tables and
// split skips reading them. An entry is keyed by everything the loaded ground truth depends on: the
// database folder, the split's resolved scene list, and the identity (size, modification time in ns,
// inode, device) of every table load_ground_truth reads; a changed table or split is a different key
// and is never served. Entries are written to a temporary file and renamed into place, so two
// processes writing the same entry at once both leave a complete file. The cache only saves time: a
// loaded entry is the same GroundTruth the tables give.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "scoretrack/eval/ground_truth.hpp"

namespace scoretrack::eval {

// Where entries live unless told otherwise: $SCORETRACK_CACHE_DIR, else $XDG_CACHE_HOME/scoretrack,
// else $HOME/.cache/scoretrack; empty if none of them is set.
std::filesystem::path default_cache_dir();

struct GtCacheOptions {
  bool enabled = true;
  std::filesystem::path dir;  // empty = default_cache_dir()
  // Databases whose tables are smaller load in well under a second: not worth an entry.
  std::uint64_t min_table_bytes = 32ull << 20;
};

struct GtCacheOutcome {
  bool hit = false;
  bool written = false;
  std::filesystem::path entry;  // the entry file (empty when the cache is off)
};

// The cache key of a request: a text naming the folder, split, scenes and table identities.
std::string gt_cache_key(const GtLoadRequest& request);

// load_ground_truth through the cache: a valid entry is read, otherwise the tables are loaded and the
// entry written (a cache that cannot be written only costs a warning).
GroundTruth load_ground_truth_cached(const GtLoadRequest& request, const GtCacheOptions& options,
                                     GtCacheOutcome* outcome = nullptr);

// Serialisation of a GroundTruth with its key (exposed for tests). read returns nothing if the file is
// not a complete entry for `key`.
std::string serialize_ground_truth(const GroundTruth& gt, const std::string& key);
std::optional<GroundTruth> deserialize_ground_truth(std::string_view bytes, const std::string& key);

}  // namespace scoretrack::eval
