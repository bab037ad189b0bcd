#include "scoretrack/fusion/camera_relinker.hpp"

#include <cmath>

#include "scoretrack/fusion/pair_matching.hpp"

namespace scoretrack::fusion {

CameraRelinker::CameraRelinker(const tracking::FusionConfig& config) : config_(config) {
  // The relinking is a PairMatcher problem with unscaled gates: v_min = v_max = 1 makes every factor 1.
  config_.max_distance = config.relink_max_distance;
  config_.matching = config.relink_matching;
  config_.v_min = config_.v_max = 1.0;
  config_.v_weight = 0.0;
}

void CameraRelinker::reset_scene() {
  counter_ = 1;
  first_ = true;
  previous_.clear();
}

void CameraRelinker::relink(std::span<SecondTracklet> frame) {
  if (first_) {  // centerTrack_id_rearrangement.py 155-162
    first_ = false;
    for (auto& t : frame) t.id = counter_++;
  } else {
    // Rows: this frame's boxes; columns: the previous frame's (create_distance_matrix 46-73 with
    // tracker.greedy_assignment, or scipy's assignment filtered to allowed pairs, 170-185).
    std::vector<FirstTracklet> rows(frame.size());
    for (std::size_t i = 0; i < frame.size(); ++i) {
      rows[i].box = frame[i].box;
      rows[i].ct = {frame[i].box.translation[0], frame[i].box.translation[1]};
    }
    PairMatcher matcher(config_);
    const auto& match = matcher.match({rows, previous_, nullptr});
    for (std::size_t i = 0; i < frame.size(); ++i) {
      const int j = match[i];
      frame[i].id = j >= 0 ? previous_[static_cast<std::size_t>(j)].id : counter_++;
    }
  }
  previous_.assign(frame.begin(), frame.end());
}

}  // namespace scoretrack::fusion
