// Differential: one sample's box array read with the fast path (On-Demand) and with the DOM only, for
// both submission kinds. The two must give the same boxes, bit for bit, or the same error.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/submission_reader.hpp"

namespace {

using scoretrack::io::SubmissionBox;
using scoretrack::io::SubmissionReaderOptions;

struct Outcome {
  std::vector<SubmissionBox> boxes;
  std::vector<std::string> ids;
  std::string error;
};

Outcome read(const std::string& padded, std::size_t size, SubmissionReaderOptions options, bool fast) {
  options.fast_path = fast;
  scoretrack::io::SampleParser parser("f.json", options);
  Outcome out;
  try {
    const auto boxes = parser.parse(padded.data(), size, {"s", 0, size});
    out.boxes.assign(boxes.begin(), boxes.end());
    for (const auto& b : boxes) out.ids.emplace_back(b.tracking_id);
  } catch (const scoretrack::InputError& e) {
    out.error = e.what();
  }
  return out;
}

bool same(const SubmissionBox& a, const SubmissionBox& b) {
  const auto bits = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return bits(a.translation, b.translation) && bits(a.size, b.size) && bits(a.rotation, b.rotation) &&
         bits(a.velocity, b.velocity) && bits(a.score, b.score) && a.name == b.name &&
         a.attribute == b.attribute && a.num_pts == b.num_pts && a.detection_name == b.detection_name &&
         a.has_score == b.has_score;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string padded(reinterpret_cast<const char*>(data), size);
  padded.append(scoretrack::io::SampleParser::padding(), '\0');
  SubmissionReaderOptions detection;
  SubmissionReaderOptions tracking;
  tracking.kind = scoretrack::io::SubmissionKind::tracking;
  tracking.allow_non_finite_velocity = true;
  for (SubmissionReaderOptions options : {detection, tracking}) {
    options.read_detection_fields = size % 2 == 0;
    const Outcome dom = read(padded, size, options, false);
    const Outcome fast = read(padded, size, options, true);
    if (dom.error != fast.error || dom.ids != fast.ids || dom.boxes.size() != fast.boxes.size()) std::abort();
    for (std::size_t i = 0; i < dom.boxes.size(); ++i)
      if (!same(dom.boxes[i], fast.boxes[i])) std::abort();
  }
  return 0;
}
