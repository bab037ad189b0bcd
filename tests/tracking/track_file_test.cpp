// track_file scene by scene on several threads writes the same bytes as the frame loop on one thread,
// for every preset, per-class trackers, any number of workers and read-ahead budget, and fails with the
// same error: the first in frame order.
#include "scoretrack/tracking/track_file.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../io/test_files.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/io/frames.hpp"

namespace scoretrack::tracking {
namespace {

const std::string kData = std::string(SCORETRACK_SOURCE_DIR) + "/data_samples";

TrackRunOptions one_thread() {
  TrackRunOptions options;
  options.threads = 1;
  return options;
}

std::string track_serially(const TrackerConfig& config, const std::filesystem::path& detections,
                           const std::vector<io::Frame>& frames, const std::filesystem::path& out) {
  track_file(config, detections, frames, out, one_thread());
  return testing::read_file(out);
}

// The error message of a run, or "" if it succeeded.
template <typename Run>
std::string error_of(Run run) {
  try {
    run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<std::pair<std::string, TrackerConfig>> configs() {
  std::vector<std::pair<std::string, TrackerConfig>> out;
  for (const char* name : {"centerpoint", "cbmot-count", "cbmot-score", "scoretrack"})
    out.emplace_back(name, *preset(name));
  // Per-class trackers interleave their ids (id * trackers + tracker): each is shifted on its own.
  out.emplace_back("per-class", parse_config_text(R"({"per_class": {"car": {"decay": 0.3},
      "pedestrian": {"max_age": 2}, "bus": {}}})",
                                                  "per-class", *preset("cbmot-score")));
  return out;
}

TEST(TrackFile, ScenesOnSeveralThreadsWriteTheBytesOfOneThread) {
  const testing::TempDir dir;
  const auto frames = io::read_frames_meta(kData + "/frames_meta.json");
  ASSERT_TRUE(splits_into_scenes(frames));
  const std::filesystem::path detections = kData + "/detections.json";
  for (const auto& [name, config] : configs()) {
    const std::string serial = track_serially(config, detections, frames, dir.path() / "serial.json");
    for (unsigned workers : {1u, 2u, 3u, 8u}) {
      // A budget below one scene's bytes: the scan waits for the writer after every scene.
      for (std::size_t budget : {std::size_t{1}, std::size_t{64} << 20}) {
        const auto out = dir.path() / "scenes.json";
        const auto stats = track_file_by_scenes(config, detections, frames, out, {}, workers,
                                                {.max_bytes_in_flight = budget});
        EXPECT_EQ(testing::read_file(out), serial) << name << ", " << workers << " workers";
        EXPECT_EQ(stats.frames, frames.size());
      }
    }
  }
}

TEST(TrackFile, StatsOfScenesAddUpToTheOneThreadRun) {
  const testing::TempDir dir;
  const auto frames = io::read_frames_meta(kData + "/frames_meta.json");
  const std::filesystem::path detections = kData + "/detections.json";
  const auto config = *preset("cbmot-score");
  const auto a = track_file(config, detections, frames, dir.path() / "a.json", one_thread());
  const auto b = track_file_by_scenes(config, detections, frames, dir.path() / "b.json", {}, 2);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.scenes, b.scenes);
  EXPECT_EQ(a.detections_read, b.detections_read);
  EXPECT_EQ(a.boxes_written, b.boxes_written);
  EXPECT_EQ(a.tracks, b.tracks);
  EXPECT_EQ(a.frames_without_detections, b.frames_without_detections);
}

// Frames of several scenes; sample i's boxes are `boxes(i)`.
struct SmallSet {
  std::vector<io::Frame> frames;
  std::string text(const std::function<std::string(std::size_t)>& boxes) const {
    std::string s = R"({"meta": {"use_lidar": true}, "results": {)";
    for (std::size_t i = 0; i < frames.size(); ++i)
      s.append(i ? ", \"" : "\"").append(frames[i].token).append("\": [").append(boxes(i)).append("]");
    return s.append("}}");
  }
};

SmallSet small_set(std::size_t scenes, std::size_t frames_per_scene) {
  SmallSet set;
  for (std::size_t s = 0; s < scenes; ++s) {
    for (std::size_t f = 0; f < frames_per_scene; ++f) {
      std::string token = "s";
      token.append(std::to_string(s)).append("f").append(std::to_string(f));
      set.frames.push_back(
          io::Frame{.token = token,
                    .timestamp = 100.0 * static_cast<double>(s) + 0.5 * static_cast<double>(f),
                    .first = f == 0});
    }
  }
  return set;
}

std::string car(double x, double score = 0.9) {
  std::string s = R"({"sample_token": "t", "translation": [)";
  s.append(std::to_string(x))
      .append(R"(, 2.0, 1.0], "size": [2, 4, 1.5], "rotation": [1, 0, 0, 0], "velocity": [0.5, 0], )")
      .append(R"("detection_name": "car", "detection_score": )")
      .append(std::to_string(score))
      .append("}");
  return s;
}

TEST(TrackFile, TheFirstBadSampleInFrameOrderIsTheErrorWithAnyNumberOfWorkers) {
  const testing::TempDir dir;
  const SmallSet set = small_set(12, 5);
  // Bad scores in scenes 3 and 9: scene 3's is reported, as the one-thread run reports it.
  const auto path = dir.write("dets.json", set.text([](std::size_t i) {
    if (i == 17 || i == 47) return car(1.0, 7.0);
    return car(1.0 + static_cast<double>(i % 5)).append(", ").append(car(30.0));
  }));
  const auto config = *preset("cbmot-score");
  const std::string serial =
      error_of([&] { track_file(config, path, set.frames, dir.path() / "a.json", one_thread()); });
  ASSERT_NE(serial.find("s3f2"), std::string::npos) << serial;
  for (unsigned workers : {1u, 2u, 4u}) {
    EXPECT_EQ(
        error_of([&] { track_file_by_scenes(config, path, set.frames, dir.path() / "b.json", {}, workers); }),
        serial);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "b.json"));
  }
}

TEST(TrackFile, ABadSampleBeforeABrokenFileIsTheError) {
  const testing::TempDir dir;
  const SmallSet set = small_set(6, 4);
  std::string text = set.text([](std::size_t i) { return i == 9 ? car(1.0, -1.0) : car(1.0); });
  const std::string truncated = text.substr(0, text.size() - 200);  // the scan fails in scene 5
  const auto config = *preset("cbmot-score");
  for (const std::string& content : {truncated, text}) {
    const auto path = dir.write("dets.json", content);
    const std::string serial =
        error_of([&] { track_file(config, path, set.frames, dir.path() / "a.json", one_thread()); });
    ASSERT_NE(serial.find("s2f1"), std::string::npos) << serial;
    EXPECT_EQ(error_of([&] { track_file_by_scenes(config, path, set.frames, dir.path() / "b.json", {}, 2); }),
              serial);
  }
  // Without the bad box, the scan's own error.
  const std::string clean = set.text([](std::size_t) { return car(1.0); });
  const auto path = dir.write("dets.json", clean.substr(0, clean.size() - 200));
  const std::string serial =
      error_of([&] { track_file(config, path, set.frames, dir.path() / "a.json", one_thread()); });
  ASSERT_FALSE(serial.empty());
  EXPECT_EQ(error_of([&] { track_file_by_scenes(config, path, set.frames, dir.path() / "b.json", {}, 2); }),
            serial);
}

TEST(TrackFile, SamplesOutOfFrameOrderAndMissingSamplesTrackAsInOneThread) {
  const testing::TempDir dir;
  SmallSet set = small_set(5, 6);
  // The file lists scenes backwards and leaves out every seventh frame.
  std::string s = R"({"results": {)";
  bool first = true;
  for (std::size_t i = set.frames.size(); i-- > 0;) {
    if (i % 7 == 3) continue;
    s.append(first ? "\"" : ", \"").append(set.frames[i].token).append("\": [");
    s.append(car(1.0 + 0.2 * static_cast<double>(i % 6))).append(", ");
    s.append(car(20.0 - static_cast<double>(i % 6), 0.4)).append("]");
    first = false;
  }
  const auto path = dir.write("dets.json", s.append("}}"));
  for (const auto& [name, config] : configs()) {
    const std::string serial = track_serially(config, path, set.frames, dir.path() / "a.json");
    track_file_by_scenes(config, path, set.frames, dir.path() / "b.json", {}, 3);
    EXPECT_EQ(testing::read_file(dir.path() / "b.json"), serial) << name;
  }
}

TEST(TrackFile, OneSceneOrOverlongScenesDoNotSplit) {
  const SmallSet one = small_set(1, 10);
  EXPECT_FALSE(splits_into_scenes(one.frames));
  const SmallSet two = small_set(2, 10);
  EXPECT_TRUE(splits_into_scenes(two.frames));
  EXPECT_FALSE(splits_into_scenes(two.frames, {.max_scene_frames = 9}));
}

}  // namespace
}  // namespace scoretrack::tracking
