#pragma once
// Ground truth of one evaluation split, loaded once from the nuScenes tables and kept in memory so that
// many evaluations (scoretrack sweep) can reuse it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "scoretrack/core/box.hpp"

namespace scoretrack::eval {

struct GtBox {
  Vec3 translation{};
  Vec3 size{};
  Quat rotation{1.0, 0.0, 0.0, 0.0};
  ObjectClass name = ObjectClass::car;  // one of the 7 tracking classes
  std::string instance_token;           // the GT tracking_id
  int num_pts = 0;                      // num_lidar_pts + num_radar_pts
};

// A static_object.bicycle_rack annotation: bicycles and motorcycles inside it are not evaluated.
struct RackBox {
  Vec3 translation{};
  Vec3 size{};
  Quat rotation{1.0, 0.0, 0.0, 0.0};
};

struct GtSample {
  std::string token;
  std::int64_t timestamp = 0;  // microseconds
  Vec3 ego_translation{};      // ego pose of the sample's LIDAR_TOP key frame
  std::vector<GtBox> boxes;    // tracking-class annotations in sample_annotation table order
  std::vector<RackBox> racks;
};

struct GtScene {
  std::string token;
  std::string name;
  std::vector<GtSample> samples;  // first_sample_token along `next`
};

struct SampleRef {
  std::uint32_t scene = 0;
  std::uint32_t sample = 0;
};

struct GroundTruth {
  std::string split;          // for messages
  bool custom_split = false;  // extra samples in results are tolerated (devkit custom-split path)
  std::vector<GtScene> scenes;

  // Rebuilds the token index; call after filling `scenes` by hand.
  void build_index();
  std::optional<SampleRef> find(const std::string& token) const;
  std::size_t num_samples() const { return index_.size(); }

 private:
  std::unordered_map<std::string, SampleRef> index_;
};

struct GtLoadRequest {
  std::filesystem::path dataroot;
  std::string version;              // e.g. v1.0-trainval
  std::string split;                // official or splits.json name; ignored when `scenes` is set
  std::vector<std::string> scenes;  // explicit scene names (custom list), optional
};

// Reads DATAROOT/VERSION/{scene,sample,sample_annotation,instance,category,sample_data,calibrated_sensor,
// sensor,ego_pose}.json, streaming the big tables record by record. Throws InputError naming the table and
// the record (index, token) for missing tables or fields, broken sample chains and samples without a
// LIDAR_TOP key frame; ConfigError for an unknown split or a version mismatch.
GroundTruth load_ground_truth(const GtLoadRequest& request);

}  // namespace scoretrack::eval
