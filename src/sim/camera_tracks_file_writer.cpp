#include "camera_tracks_file_writer.hpp"

#include "scoretrack/sim/detector.hpp"

namespace scoretrack::sim {

CameraTracksFileWriter::CameraTracksFileWriter(const std::filesystem::path& target) : file_(target) {}

void CameraTracksFileWriter::add_sample(const std::string& sample_token,
                                        const std::vector<CameraBox>& boxes) {
  auto& j = file_.begin_sample(sample_token);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const CameraBox& b = boxes[i];
    if (i) j.raw(", ");
    write_box_head(j, sample_token, b);
    j.raw(", \"tracking_id\": ").integer(static_cast<std::int64_t>(b.tracking_id));
    j.raw(", \"tracking_name\": ").string(class_name(b.name));
    j.raw(", \"tracking_score\": ").number(b.score);
    j.raw(", \"detection_name\": ").string(class_name(b.name));
    j.raw(", \"detection_score\": ").number(b.score);
    j.raw(", \"attribute_name\": ").string(centerpoint_attribute(b.name, b.velocity)).raw('}');
  }
  file_.end_sample();
}

void CameraTracksFileWriter::finish() {
  file_.finish(/*use_camera=*/true, /*use_lidar=*/false);
}

}  // namespace scoretrack::sim
