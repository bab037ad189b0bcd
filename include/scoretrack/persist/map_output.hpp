#pragma once
// JSON outputs of the persist command: the object map and the per-frame association log.
#include <filesystem>
#include <string>
#include <vector>

#include "scoretrack/persist/object_map.hpp"
#include "scoretrack/persist/ois_config.hpp"

namespace scoretrack::persist {

struct SequenceResult {
  std::string name;
  std::vector<ObjectRecord> objects;
  std::vector<FrameAssociations> log;
};

// Runs a fresh ObjectMap over each sequence.
std::vector<SequenceResult> build_object_maps(const std::vector<OisSequence>& sequences,
                                              const OisConfig& config);

std::string object_map_json(const std::vector<SequenceResult>& results, const OisConfig& config);
std::string association_log_json(const std::vector<SequenceResult>& results);

// Both written atomically (temporary file, then rename).
void write_object_map(const std::filesystem::path& path, const std::vector<SequenceResult>& results,
                      const OisConfig& config);
void write_association_log(const std::filesystem::path& path, const std::vector<SequenceResult>& results);

}  // namespace scoretrack::persist
