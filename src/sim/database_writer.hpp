#pragma once
// Streams the 13 nuScenes tables of DATAROOT/VERSION scene by scene (the fixed vocabularies, logs and
// maps at the end) and writes the map mask files the devkit insists on opening.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "scoretrack/sim/random.hpp"
#include "scoretrack/sim/tokens.hpp"
#include "scoretrack/sim/world.hpp"
#include "streamed_json_file.hpp"

namespace scoretrack::sim {

struct LogInfo {
  std::string token;
  std::string logfile;  // e.g. n015-2018-07-18-11-07-57+0800
  std::string vehicle;
  std::string date_captured;
  std::size_t location = 0;  // index into kLocations
};

struct SceneInfo {
  std::size_t index = 0;  // position in the output, used for tokens
  std::string name;
  std::string description;
  std::size_t log = 0;  // index into the logs given to finish()
};

class DatabaseWriter {
 public:
  // full_sensor_set: every sensor of the car with its own calibration, sweeps and ego poses
  // (simulate --trainval); otherwise one LIDAR_TOP key frame per sample.
  DatabaseWriter(const std::filesystem::path& dataroot, const std::string& version,
                 const TokenFactory& tokens, bool full_sensor_set = false);
  DatabaseWriter(const DatabaseWriter&) = delete;
  DatabaseWriter& operator=(const DatabaseWriter&) = delete;
  ~DatabaseWriter();

  // Writes the scene and its samples, sample_data, ego poses, calibration, instances and annotations.
  // `sensor_rng` drives the sensor clocks of the full sensor set (unused otherwise).
  void add_scene(const SceneInfo& scene, const std::string& log_token, const std::string& logfile,
                 const SceneWorld& world, Rng* sensor_rng = nullptr);
  // Writes the remaining tables and commits every file.
  void finish(const std::vector<LogInfo>& logs);

  std::uint64_t bytes_written() const;
  std::size_t instances() const { return instances_; }
  std::size_t annotations() const { return annotations_; }

 private:
  StreamedJsonFile& open(const std::string& table);
  // The calibrations, sample_data and ego poses of all twelve sensors of one scene.
  void add_sensor_records(const SceneInfo& scene, const std::string& logfile, const SceneWorld& world,
                          Rng& rng);

  std::filesystem::path dataroot_;
  std::filesystem::path table_dir_;
  const TokenFactory& tokens_;
  std::vector<std::unique_ptr<StreamedJsonFile>> files_;
  StreamedJsonFile *scene_, *sample_, *sample_data_, *ego_pose_, *calibrated_sensor_, *instance_,
      *annotation_;
  std::size_t instances_ = 0, annotations_ = 0;
  std::uint64_t extra_bytes_ = 0;
  bool full_sensor_set_ = false;
};

}  // namespace scoretrack::sim
