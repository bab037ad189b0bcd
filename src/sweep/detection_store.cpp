#include "scoretrack/sweep/detection_store.hpp"

#include <unordered_map>

#include "scoretrack/io/submission_reader.hpp"

namespace scoretrack::sweep {

CompactBox compact(const Box& b) {
  CompactBox c;
  c.translation = b.translation;
  c.velocity = b.velocity;
  c.score = b.score;
  for (std::size_t i = 0; i < 3; ++i) c.size[i] = static_cast<float>(b.size[i]);
  for (std::size_t i = 0; i < 4; ++i) c.rotation[i] = static_cast<float>(b.rotation[i]);
  c.name = b.name;
  c.attribute = b.attribute;
  return c;
}

DetectionStore::DetectionStore(const std::filesystem::path& path, std::vector<io::Frame> frames)
    : frames_(std::move(frames)) {
  std::unordered_map<std::string_view, std::size_t> frame_of;
  frame_of.reserve(frames_.size());
  for (std::size_t i = 0; i < frames_.size(); ++i) frame_of.emplace(frames_[i].token, i);

  // Parse every sample once during the scan; boxes land per frame in file order, then are laid out
  // flat in frame order. Per-frame vectors are temporary and freed frame by frame while flattening.
  std::vector<std::vector<CompactBox>> per_frame(frames_.size());
  found_.assign(frames_.size(), 0);
  io::ScanVisitor visitor;
  visitor.parse_now = [&](std::string_view token) {
    if (frame_of.count(token)) return true;
    ++stats_.extra_samples;
    return false;
  };
  visitor.on_parsed = [&](const io::SampleSlice& slice, std::span<const io::SubmissionBox> parsed) {
    const std::size_t f = frame_of.at(slice.token);
    found_[f] = 1;
    auto& dst = per_frame[f];
    dst.reserve(parsed.size());
    for (const auto& b : parsed) dst.push_back(compact(b));
  };
  io::SubmissionReader reader(
      path, io::SubmissionReaderOptions{.kind = io::SubmissionKind::detection, .read_detection_fields = true},
      visitor);

  std::uint64_t total = 0;
  for (const auto& v : per_frame) total += v.size();
  boxes_.reserve(total);
  offsets_.reserve(frames_.size() + 1);
  offsets_.push_back(0);
  for (std::size_t f = 0; f < frames_.size(); ++f) {
    boxes_.insert(boxes_.end(), per_frame[f].begin(), per_frame[f].end());
    std::vector<CompactBox>().swap(per_frame[f]);
    offsets_.push_back(boxes_.size());
    if (!found_[f]) ++stats_.frames_without_detections;
  }
  stats_.boxes = boxes_.size();
}

DetectionStore DetectionStore::from_boxes(std::vector<io::Frame> frames,
                                          const std::vector<std::vector<Box>>& boxes) {
  DetectionStore s;
  s.frames_ = std::move(frames);
  s.offsets_.push_back(0);
  for (std::size_t f = 0; f < s.frames_.size(); ++f) {
    const bool have = f < boxes.size();
    if (have) {
      for (const auto& b : boxes[f]) s.boxes_.push_back(compact(b));
    }
    s.found_.push_back(have ? 1 : 0);
    if (!have) ++s.stats_.frames_without_detections;
    s.offsets_.push_back(s.boxes_.size());
  }
  s.stats_.boxes = s.boxes_.size();
  return s;
}

void DetectionStore::expand(std::size_t frame, std::vector<Box>& out) const {
  const auto src = boxes(frame);
  out.resize(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) {
    const CompactBox& c = src[i];
    Box& b = out[i];
    b.translation = c.translation;
    b.velocity = c.velocity;
    b.score = c.score;
    for (std::size_t k = 0; k < 3; ++k) b.size[k] = c.size[k];
    for (std::size_t k = 0; k < 4; ++k) b.rotation[k] = c.rotation[k];
    b.name = c.name;
    b.attribute = c.attribute;
  }
}

std::size_t DetectionStore::memory_bytes() const {
  return boxes_.capacity() * sizeof(CompactBox) + offsets_.capacity() * sizeof(std::uint64_t) +
         found_.capacity() + frames_.capacity() * sizeof(io::Frame);
}

}  // namespace scoretrack::sweep
