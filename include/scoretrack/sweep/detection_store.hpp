#pragma once
// Detections held in memory for many tracker runs: one flat array of compact boxes in frame order and
// an offset per frame. A box keeps what the tracker uses (translation, velocity, score, class) at full
// precision and what it only passes through (size, rotation) as float, ~80 bytes instead of the
// ~110 of a Box, so val-scale detections (3M boxes) take about 250 MB.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/io/frames.hpp"

namespace scoretrack::sweep {

struct CompactBox {
  Vec3 translation{};
  Vec2 velocity{};
  double score = 0.0;
  std::array<float, 3> size{};
  std::array<float, 4> rotation{1.0f, 0.0f, 0.0f, 0.0f};
  ObjectClass name = ObjectClass::car;
  BoxAttribute attribute = BoxAttribute::none;  // for the fusion stage's medians (no extra bytes)
};

struct DetectionStoreStats {
  std::size_t frames_without_detections = 0;
  std::size_t extra_samples = 0;  // samples of the file outside the frame list (skipped)
  std::uint64_t boxes = 0;
};

class DetectionStore {
 public:
  DetectionStore() = default;
  // Reads `path` (a detection submission) once, keeping the samples of `frames`.
  DetectionStore(const std::filesystem::path& path, std::vector<io::Frame> frames);

  const std::vector<io::Frame>& frames() const { return frames_; }
  std::size_t size() const { return frames_.size(); }
  bool found(std::size_t frame) const { return found_[frame] != 0; }
  std::span<const CompactBox> boxes(std::size_t frame) const {
    return {boxes_.data() + offsets_[frame], boxes_.data() + offsets_[frame + 1]};
  }
  // Frame `frame`'s boxes as tracker input, into `out` (reused between calls).
  void expand(std::size_t frame, std::vector<Box>& out) const;
  const DetectionStoreStats& stats() const { return stats_; }
  std::size_t memory_bytes() const;

  // For tests and in-memory callers: builds a store from boxes per frame.
  static DetectionStore from_boxes(std::vector<io::Frame> frames, const std::vector<std::vector<Box>>& boxes);

 private:
  std::vector<io::Frame> frames_;
  std::vector<CompactBox> boxes_;
  std::vector<std::uint64_t> offsets_;  // frames_.size() + 1 entries
  std::vector<unsigned char> found_;
  DetectionStoreStats stats_;
};

CompactBox compact(const Box& b);

}  // namespace scoretrack::sweep
