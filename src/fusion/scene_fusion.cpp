#include "scoretrack/fusion/scene_fusion.hpp"

#include <algorithm>
#include <numeric>

namespace scoretrack::fusion {

SceneFusion::SceneFusion(const tracking::FusionConfig& config, std::size_t max_boxes_per_sample,
                         const std::vector<io::Frame>& frames, SecondSource second, FusedSink sink)
    : config_(config),
      limit_(max_boxes_per_sample),
      frames_(frames),
      second_(std::move(second)),
      sink_(std::move(sink)),
      method_(make_fusion_method(config)),
      relinker_(config) {
  medians_.clear();
}

void SceneFusion::add_frame(std::size_t frame_index, std::vector<FirstTracklet> tracklets,
                            std::span<const Box> detections) {
  if (frames_[frame_index].first && !scene_.empty()) flush_scene();
  // fusion.py update_scene_velos: every detection of the scene, any class or score.
  for (const Box& d : detections) medians_.add(d.name, d.attribute, speed_of(d.velocity));
  scene_.emplace_back(frame_index, std::move(tracklets));
}

void SceneFusion::finish() {
  if (!scene_.empty()) flush_scene();
}

void SceneFusion::flush_scene() {
  medians_.finish();
  method_->reset_scene();
  relinker_.reset_scene();
  scene_max_common_ = -1;
  for (auto& [index, first] : scene_) {
    second_frame_.clear();
    second_(index, second_frame_);
    stats_.second_boxes_read += second_frame_.size();
    if (config_.relink == tracking::Relinking::cbmot) relinker_.relink(second_frame_);
    fused_.clear();
    method_->fuse({first, second_frame_, &medians_}, fused_);
    emit(index, fused_);
  }
  scene_.clear();
  medians_.clear();
  scene_base_ += static_cast<std::uint64_t>(scene_max_common_ + 2);
}

void SceneFusion::emit(std::size_t frame_index, std::vector<FusedBox>& fused) {
  written_.clear();
  for (const FusedBox& f : fused) {
    scene_max_common_ = std::max(scene_max_common_, f.id);
    // main.py 238-266: boxes of tracklets with active < min_hits and classes outside the output are
    // not written (camera-only boxes carry no activity and always pass that test).
    if (f.writable) written_.push_back({f.box, scene_base_ + static_cast<std::uint64_t>(f.id + 1)});
  }
  if (written_.size() > limit_) {
    // Keep the highest scores, in their original order (stable on ties), as the tracker's own limit.
    order_.resize(written_.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
      return written_[a].box.score > written_[b].box.score;
    });
    order_.resize(limit_);
    std::sort(order_.begin(), order_.end());
    std::vector<TrackedBox> kept;
    kept.reserve(limit_);
    for (std::size_t i : order_) kept.push_back(written_[i]);
    stats_.boxes_dropped_over_limit += written_.size() - limit_;
    ++stats_.samples_over_limit;
    written_.swap(kept);
  }
  for (const auto& b : written_) {
    if (b.id >= id_written_.size())
      id_written_.resize(std::max<std::size_t>(2 * id_written_.size(), b.id + 1));
    if (!id_written_[b.id]) {
      id_written_[b.id] = true;
      ++stats_.tracks;
    }
  }
  stats_.boxes_written += written_.size();
  ++stats_.frames;
  sink_(frames_[frame_index], written_);
}

}  // namespace scoretrack::fusion
