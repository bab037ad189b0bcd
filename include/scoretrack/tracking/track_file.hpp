#pragma once
// The whole `track` command, reading DETECTIONS and writing OUTPUT atomically, scene by scene on several
// threads. Scenes are independent (every tracker forgets its tracklets
// at a scene start), so the calling thread scans the detection file and hands each scene's raw samples to
// a worker, which parses, tracks (a FrameLoop of its own) and formats it. Scenes are written in frame
// order with their ids shifted by the ids the scenes before them issued (shift_ids), so the file is
// byte-identical to the one-thread run's, and errors come out as there: the first in frame order.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "scoretrack/io/frames.hpp"
#include "scoretrack/tracking/track_runner.hpp"

namespace scoretrack::tracking {

struct ScenePipelineLimits {
  std::size_t max_scene_frames = 2000;          // longer scenes: the one-thread run (memory per scene)
  std::size_t max_bytes_in_flight = 64u << 20;  // raw detections read ahead of the writer
};

// Whether a frame list is worth splitting: at least two scenes, none longer than the limit.
bool splits_into_scenes(const std::vector<io::Frame>& frames, const ScenePipelineLimits& limits = {});

// The whole `track` command: track_file_by_scenes with options.threads workers where the frame list
// splits_into_scenes and no on_matches sink is given, else the frame loop (track_detections) on one thread.
TrackRunStats track_file(const TrackerConfig& config, const std::filesystem::path& detections,
                         const std::vector<io::Frame>& frames, const std::filesystem::path& output,
                         const TrackRunOptions& options = {});

// The output of track_file with `workers` worker threads (at least 1); options.on_matches must be empty.
TrackRunStats track_file_by_scenes(const TrackerConfig& config, const std::filesystem::path& detections,
                                   const std::vector<io::Frame>& frames, const std::filesystem::path& output,
                                   const TrackRunOptions& options, unsigned workers,
                                   const ScenePipelineLimits& limits = {});

}  // namespace scoretrack::tracking
