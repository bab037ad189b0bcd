#pragma once
// Streams camera_tracks.json as CenterTrack writes its nuScenes tracking output: a tracking submission
// whose boxes also carry detection_name, detection_score and attribute_name, with integer tracking ids.
#include <filesystem>
#include <string>
#include <vector>

#include "scoretrack/sim/camera_tracker.hpp"
#include "submission_file.hpp"

namespace scoretrack::sim {

class CameraTracksFileWriter {
 public:
  explicit CameraTracksFileWriter(const std::filesystem::path& target);
  void add_sample(const std::string& sample_token, const std::vector<CameraBox>& boxes);
  void finish();
  std::uint64_t bytes_written() const { return file_.bytes(); }

 private:
  SubmissionFile file_;
};

}  // namespace scoretrack::sim
