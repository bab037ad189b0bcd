#pragma once
// The second source of the fusion stage read from a tracking submission (a CenterTrack output): every
// sample of the frame list must be present; boxes are read per frame by offset (no DOM of the file).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "scoretrack/fusion/fusion_frame.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/io/submission_reader.hpp"

namespace scoretrack::fusion {

// Ids of a submission as the numbers CBMOT's id log compares (a float64 array): integral numeric ids are
// their value; any other id (a string, as devkit submissions write them) is kept apart by identity, mapped
// to -2, -3, ... within the scene.
class SceneIdMap {
 public:
  void reset() { strings_.clear(); }
  std::int64_t id(std::string_view tracking_id);

 private:
  std::unordered_map<std::string, std::int64_t> strings_;
};

class SecondSourceFile {
 public:
  // Scans the file; throws InputError for a sample of the frame list that is absent and, unless
  // ignore_extra_samples, for samples outside it.
  SecondSourceFile(const std::filesystem::path& path, const std::vector<io::Frame>& frames,
                   bool ignore_extra_samples, ClassSet output_classes);
  void load(std::size_t frame_index, std::vector<SecondTracklet>& out);
  std::size_t extra_samples() const { return extra_; }
  const std::optional<std::string>& meta_json() const { return reader_.meta_json(); }

 private:
  io::SubmissionReader reader_;
  const std::vector<io::Frame>& frames_;
  ClassSet output_classes_;
  SceneIdMap ids_;
  std::size_t extra_ = 0;
};

// Checks every tracking-submission box the fusion stage reads: a tracking_score in [0, 1].
void check_fusion_box(const io::SubmissionBox& box, const std::string& file, const std::string& token,
                      std::size_t index);

}  // namespace scoretrack::fusion
