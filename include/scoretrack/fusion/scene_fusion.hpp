#pragma once
// The fusion stage over a frame sequence. CBMOT computes a scene's median speeds from all of the scene's
// detections before fusing its first frame (main.py 202-203), so the stage keeps one scene of first-source
// tracklets (a few MB) and fuses it when the next scene starts or the input ends. Per frame it reads the
// camera tracklets, relinks their ids, fuses, keeps the writable boxes, applies the per-sample box limit
// and hands the boxes, with ids unique in the file, to the sink in frame order.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/fusion/camera_relinker.hpp"
#include "scoretrack/fusion/fusion_frame.hpp"
#include "scoretrack/fusion/fusion_method.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/tracking/fusion_config.hpp"

namespace scoretrack::fusion {

// Fills `out` with the second source's tracklets of frame `frame_index` (ids as in the file).
using SecondSource = std::function<void(std::size_t frame_index, std::vector<SecondTracklet>& out)>;
using FusedSink = std::function<void(const io::Frame& frame, std::span<const TrackedBox> boxes)>;

struct FusionStats {
  std::size_t frames = 0;
  std::uint64_t second_boxes_read = 0;
  std::uint64_t boxes_written = 0;
  std::uint64_t boxes_dropped_over_limit = 0;
  std::size_t samples_over_limit = 0;
  std::uint64_t tracks = 0;  // distinct output ids written
};

class SceneFusion {
 public:
  SceneFusion(const tracking::FusionConfig& config, std::size_t max_boxes_per_sample,
              const std::vector<io::Frame>& frames, SecondSource second, FusedSink sink);
  // The next frame (frames must come in order): the first source's tracklets and the first source's
  // detections of the frame, whose speeds enter the scene's medians.
  void add_frame(std::size_t frame_index, std::vector<FirstTracklet> tracklets,
                 std::span<const Box> detections);
  void finish();  // fuses the last scene
  const FusionStats& stats() const { return stats_; }

 private:
  void flush_scene();
  void emit(std::size_t frame_index, std::vector<FusedBox>& fused);

  tracking::FusionConfig config_;
  std::size_t limit_;
  const std::vector<io::Frame>& frames_;
  SecondSource second_;
  FusedSink sink_;
  std::unique_ptr<FusionMethod> method_;
  CameraRelinker relinker_;
  SpeedMedians medians_;
  std::vector<std::pair<std::size_t, std::vector<FirstTracklet>>> scene_;
  std::vector<SecondTracklet> second_frame_;
  std::vector<FusedBox> fused_;
  std::vector<TrackedBox> written_;
  std::vector<std::size_t> order_;
  std::uint64_t scene_base_ = 0;  // output id = scene_base_ + common id + 1 (common ids are >= -1)
  std::int64_t scene_max_common_ = -1;
  std::vector<bool> id_written_;
  FusionStats stats_;
};

}  // namespace scoretrack::fusion
