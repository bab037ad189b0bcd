#include "detection_file_writer.hpp"

namespace scoretrack::sim {

DetectionFileWriter::DetectionFileWriter(const std::filesystem::path& target) : file_(target) {}

void DetectionFileWriter::add_sample(const std::string& sample_token, const std::vector<Detection>& boxes) {
  auto& j = file_.begin_sample(sample_token);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Detection& b = boxes[i];
    if (i) j.raw(", ");
    write_box_head(j, sample_token, b);
    j.raw(", \"detection_name\": ").string(class_name(b.name));
    j.raw(", \"detection_score\": ").number(static_cast<double>(b.score));
    j.raw(", \"attribute_name\": ").string(centerpoint_attribute(b.name, b.velocity)).raw('}');
  }
  file_.end_sample();
}

void DetectionFileWriter::finish() {
  file_.finish(/*use_camera=*/false, /*use_lidar=*/true);
}

}  // namespace scoretrack::sim
