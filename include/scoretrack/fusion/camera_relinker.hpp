#pragma once
// CBMOT's centerTrack_id_rearrangement.py: the camera tracker's own ids are replaced, frame by frame, by
// linking each box to the previous frame's boxes of the same scene on plain 2-D centre distance (no
// motion step), class-gated (tracking_name) with CenterPoint's gate table. A scene's first frame numbers
// its boxes 1, 2, ... in file order; later unmatched boxes take the next number. A frame after an empty
// one links to nothing.
#include <cstdint>
#include <span>
#include <vector>

#include "scoretrack/fusion/fusion_frame.hpp"
#include "scoretrack/tracking/fusion_config.hpp"

namespace scoretrack::fusion {

class CameraRelinker {
 public:
  explicit CameraRelinker(const tracking::FusionConfig& config);
  void reset_scene();
  // Rewrites the ids of one frame's tracklets (in file order).
  void relink(std::span<SecondTracklet> frame);

 private:
  tracking::FusionConfig config_;  // relink_matching and relink_max_distance are used
  std::int64_t counter_ = 1;
  bool first_ = true;
  std::vector<SecondTracklet> previous_;
};

}  // namespace scoretrack::fusion
