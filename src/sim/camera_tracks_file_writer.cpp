#include "camera_tracks_file_writer.hpp"

#include "scoretrack/sim/detector.hpp"
#include "scoretrack/sim/portable_math.hpp"

namespace scoretrack::sim {

CameraTracksFileWriter::CameraTracksFileWriter(const std::filesystem::path& target) : file_(target) {
  file_.json().raw("{\"results\": {");
}

void CameraTracksFileWriter::add_sample(const std::string& sample_token,
                                        const std::vector<CameraBox>& boxes) {
  auto& j = file_.json();
  if (!first_) j.raw(", ");
  first_ = false;
  j.string(sample_token).raw(": [");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const CameraBox& b = boxes[i];
    if (i) j.raw(", ");
    j.raw("{\"sample_token\": ").string(sample_token);
    j.raw(", \"translation\": [").number(b.translation[0]).raw(", ").number(b.translation[1]).raw(", ");
    j.number(b.translation[2]);
    j.raw("], \"size\": [").number(b.size[0]).raw(", ").number(b.size[1]).raw(", ").number(b.size[2]);
    j.raw("], \"rotation\": [")
        .number(pmath::cos(b.yaw / 2))
        .raw(", 0.0, 0.0, ")
        .number(pmath::sin(b.yaw / 2));
    j.raw("], \"velocity\": [").number(b.velocity[0]).raw(", ").number(b.velocity[1]);
    j.raw("], \"tracking_id\": ").integer(static_cast<std::int64_t>(b.tracking_id));
    j.raw(", \"tracking_name\": ").string(class_name(b.name));
    j.raw(", \"tracking_score\": ").number(b.score);
    j.raw(", \"detection_name\": ").string(class_name(b.name));
    j.raw(", \"detection_score\": ").number(b.score);
    j.raw(", \"attribute_name\": ").string(centerpoint_attribute(b.name, b.velocity)).raw('}');
  }
  j.raw(']');
}

void CameraTracksFileWriter::finish() {
  file_.json().raw(
      "}, \"meta\": {\"use_camera\": true, \"use_lidar\": false, \"use_radar\": false, \"use_map\": false, "
      "\"use_external\": false}}");
  file_.commit();
}

}  // namespace scoretrack::sim
