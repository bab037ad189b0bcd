#pragma once
// The two fusion commands: `track --fuse` (a tracker followed by the fusion stage, one streaming
// pass over the detections) and `fuse` (the fusion stage on two existing tracking submissions).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scoretrack/fusion/scene_fusion.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/tracking/fusion_config.hpp"
#include "scoretrack/tracking/point_tracker.hpp"
#include "scoretrack/tracking/track_runner.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::fusion {

struct FusionRunOptions {
  bool ignore_extra_samples = false;  // samples of either input outside the frame list are otherwise errors
  std::map<std::string, bool> meta_overrides;
  std::function<void(std::size_t done, std::size_t total)> progress;
  ClassSet output_classes = ClassSet::tracking();  // `fuse` only; `track --fuse` uses the tracker's
  std::size_t max_boxes_per_sample = 500;          // `fuse` only
};

struct FusionRunStats {
  tracking::TrackRunStats tracking;  // `track --fuse`: the tracker's side (written counts are fusion's)
  FusionStats fusion;
  std::size_t extra_samples = 0;         // first input
  std::size_t second_extra_samples = 0;  // second input
  std::size_t first_missing_samples = 0;
};

FusionRunStats track_and_fuse_file(const tracking::TrackerConfig& tracker,
                                   const tracking::FusionConfig& fusion,
                                   const std::filesystem::path& detections,
                                   const std::filesystem::path& camera, const std::vector<io::Frame>& frames,
                                   const std::filesystem::path& output, const FusionRunOptions& options = {});

FusionRunStats fuse_files(const tracking::FusionConfig& fusion, const std::filesystem::path& first,
                          const std::filesystem::path& second, const std::vector<io::Frame>& frames,
                          const std::filesystem::path& output, const FusionRunOptions& options = {});

// CBMOT's meta of a fused output (main.py 278-285): camera and lidar used, nothing else.
std::string fused_meta_json(const std::map<std::string, bool>& overrides);

}  // namespace scoretrack::fusion
