#include "scoretrack/fusion/second_source_file.hpp"

#include <charconv>
#include <unordered_set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"

namespace scoretrack::fusion {

std::int64_t SceneIdMap::id(std::string_view tracking_id) {
  // The submission reader marks ids that were JSON numbers with a leading \x01 (integral ones spelled
  // as integers).
  if (!tracking_id.empty() && tracking_id[0] == '\x01') {
    std::int64_t v = 0;
    const char* b = tracking_id.data() + 1;
    const char* e = tracking_id.data() + tracking_id.size();
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec == std::errc() && ptr == e) return v;
  }
  const auto it = strings_.find(std::string(tracking_id));
  if (it != strings_.end()) return it->second;
  const std::int64_t v = -2 - static_cast<std::int64_t>(strings_.size());
  strings_.emplace(std::string(tracking_id), v);
  return v;
}

void check_fusion_box(const io::SubmissionBox& box, const std::string& file, const std::string& token,
                      std::size_t index) {
  const auto where = sample_place(token) + ", box " + std::to_string(index);
  if (!box.has_score) throw InputError(file, where, "missing field \"tracking_score\"");
  if (!(box.score >= 0.0 && box.score <= 1.0))
    throw InputError(file, where, "\"tracking_score\" must be in [0, 1], is " + std::to_string(box.score));
}

SecondSourceFile::SecondSourceFile(const std::filesystem::path& path, const std::vector<io::Frame>& frames,
                                   bool ignore_extra_samples, ClassSet output_classes)
    : reader_(path, io::SubmissionReaderOptions{.kind = io::SubmissionKind::tracking,
                                                .read_detection_fields = true}),
      frames_(frames),
      output_classes_(output_classes) {
  std::unordered_set<std::string_view> tokens;
  tokens.reserve(frames.size());
  for (const auto& f : frames) {
    tokens.insert(f.token);
    if (!reader_.find(f.token)) {
      throw InputError(path.string(), sample_place(f.token),
                       "missing: the fused tracklets must cover every sample of the frame list");
    }
  }
  for (const auto& s : reader_.samples()) {
    if (tokens.count(s.token)) continue;
    if (!ignore_extra_samples) {
      throw InputError(path.string(), sample_place(s.token),
                       "not in the frame list (use --ignore-extra-samples to skip such samples)");
    }
    ++extra_;
  }
}

void SecondSourceFile::load(std::size_t frame_index, std::vector<SecondTracklet>& out) {
  const io::Frame& frame = frames_[frame_index];
  if (frame.first) ids_.reset();
  const auto boxes = reader_.read(*reader_.find(frame.token));
  out.clear();
  out.reserve(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const io::SubmissionBox& b = boxes[i];
    check_fusion_box(b, reader_.path().string(), frame.token, i);
    SecondTracklet t;
    t.box = b;
    // CBMOT matches on tracking_name and writes detection_name (fusion.py 81, main.py 263).
    t.written_class = b.detection_name.value_or(b.name);
    t.id = ids_.id(b.tracking_id);
    t.writable = output_classes_.contains(t.written_class);
    out.push_back(t);
  }
}

}  // namespace scoretrack::fusion
