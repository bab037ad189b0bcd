#pragma once
// What the simulator's two submission files share (detections.json, camera_tracks.json): the envelope
// {"results": {token: [box, ...], ...}, "meta": {...}} with json.dump's separators, and the head of a box
// (sample_token, translation, size, rotation, velocity) in the order CenterPoint and CenterTrack write it.
#include <cstdint>
#include <filesystem>
#include <string>

#include "scoretrack/sim/portable_math.hpp"
#include "streamed_json_file.hpp"

namespace scoretrack::sim {

class SubmissionFile {
 public:
  explicit SubmissionFile(const std::filesystem::path& target) : file_(target) {
    file_.json().raw("{\"results\": {");
  }
  // Opens the sample's list of boxes; the caller writes them and calls end_sample().
  io::JsonWriter& begin_sample(const std::string& sample_token) {
    auto& j = file_.json();
    if (!first_) j.raw(", ");
    first_ = false;
    j.string(sample_token).raw(": [");
    return j;
  }
  void end_sample() { file_.json().raw(']'); }
  // Closes the results, writes the meta flags and commits the file.
  void finish(bool use_camera, bool use_lidar) {
    auto& j = file_.json();
    j.raw("}, \"meta\": {\"use_camera\": ").raw(use_camera ? "true" : "false");
    j.raw(", \"use_lidar\": ").raw(use_lidar ? "true" : "false");
    j.raw(", \"use_radar\": false, \"use_map\": false, \"use_external\": false}}");
    file_.commit();
  }
  std::uint64_t bytes() const { return file_.bytes(); }

 private:
  StreamedJsonFile file_;
  bool first_ = true;
};

// `{"sample_token": ..., "translation": [...], "size": [...], "rotation": [...], "velocity": [...]` of a box
// with translation, size, yaw and velocity; the caller adds its own fields and the closing brace.
template <class SimBox>
void write_box_head(io::JsonWriter& j, const std::string& sample_token, const SimBox& b) {
  j.raw("{\"sample_token\": ").string(sample_token);
  j.raw(", \"translation\": [").number(b.translation[0]).raw(", ").number(b.translation[1]).raw(", ");
  j.number(b.translation[2]);
  j.raw("], \"size\": [").number(static_cast<double>(b.size[0])).raw(", ");
  j.number(static_cast<double>(b.size[1])).raw(", ").number(static_cast<double>(b.size[2]));
  // A quaternion about +z, as CenterPoint builds it from the yaw.
  j.raw("], \"rotation\": [").number(pmath::cos(b.yaw / 2)).raw(", 0.0, 0.0, ").number(pmath::sin(b.yaw / 2));
  j.raw("], \"velocity\": [").number(b.velocity[0]).raw(", ").number(b.velocity[1]).raw(']');
}

}  // namespace scoretrack::sim
