#pragma once
// Streams a CenterPoint-style detection submission: {"results": {token: [box, ...], ...}, "meta": {...}},
// with json.dump's separators and CenterPoint's field order.
#include <filesystem>
#include <string>
#include <vector>

#include "scoretrack/sim/detector.hpp"
#include "submission_file.hpp"

namespace scoretrack::sim {

class DetectionFileWriter {
 public:
  explicit DetectionFileWriter(const std::filesystem::path& target);
  void add_sample(const std::string& sample_token, const std::vector<Detection>& boxes);
  void finish();
  std::uint64_t bytes_written() const { return file_.bytes(); }

 private:
  SubmissionFile file_;
};

}  // namespace scoretrack::sim
