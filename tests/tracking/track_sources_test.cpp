// The frame loop over in-memory detections (what the Python binding passes) equals the loop over the
// file, and FrameTracker steps a whole config as the loop does.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/io/submission_reader.hpp"
#include "scoretrack/tracking/track_runner.hpp"

namespace scoretrack::tracking {
namespace {

const std::string kData = std::string(SCORETRACK_SOURCE_DIR) + "/data_samples";

struct Written {
  std::string token;
  std::vector<TrackedBox> boxes;
};

bool same(const std::vector<Written>& a, const std::vector<Written>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t f = 0; f < a.size(); ++f) {
    if (a[f].token != b[f].token || a[f].boxes.size() != b[f].boxes.size()) return false;
    for (std::size_t i = 0; i < a[f].boxes.size(); ++i) {
      const auto &x = a[f].boxes[i], &y = b[f].boxes[i];
      if (x.id != y.id || x.age != y.age || x.active != y.active || x.box.translation != y.box.translation ||
          x.box.rotation != y.box.rotation || x.box.score != y.box.score || x.box.name != y.box.name)
        return false;
    }
  }
  return true;
}

DetectionSamples read_all(const std::string& path) {
  io::SubmissionReader reader(path);
  DetectionSamples d;
  d.meta_json = reader.meta_json();
  for (const auto& s : reader.samples()) {
    const auto boxes = reader.read(s);
    d.samples.emplace_back(s.token, std::vector<Box>(boxes.begin(), boxes.end()));
  }
  return d;
}

TEST(TrackSources, InMemoryDetectionsTrackAsTheFile) {
  const auto frames = io::read_frames_meta(kData + "/frames_meta.json");
  const auto detections = read_all(kData + "/detections.json");
  for (const char* name : {"centerpoint", "cbmot-count", "cbmot-score"}) {
    const auto config = *preset(name);
    std::vector<Written> from_file, from_memory;
    auto sink_to = [](std::vector<Written>& out) {
      return [&out](const io::Frame& f, std::span<const TrackOutput> b) {
        out.push_back({f.token, {b.begin(), b.end()}});
      };
    };
    std::string meta_file, meta_memory;
    const auto a =
        track_detections(config, kData + "/detections.json", frames, sink_to(from_file), {}, meta_file);
    const auto b = track_detection_samples(config, detections, "detections", frames, sink_to(from_memory), {},
                                           meta_memory);
    EXPECT_TRUE(same(from_file, from_memory)) << name;
    EXPECT_EQ(meta_file, meta_memory);
    EXPECT_EQ(a.boxes_written, b.boxes_written);
    EXPECT_EQ(a.tracks, b.tracks);
    EXPECT_GT(a.boxes_written, 1000u);

    // FrameTracker stepped by hand with the lags of the frame list gives the same boxes.
    FrameTracker tracker(config);
    std::size_t f = 0;
    double last = 0;
    for (const auto& frame : frames) {
      if (frame.first) {
        tracker.reset();
        last = frame.timestamp;
      }
      std::vector<Box> boxes;
      for (const auto& [token, b] : detections.samples)
        if (token == frame.token) boxes = b;
      const auto out = tracker.step(boxes, frame.timestamp - last);
      last = frame.timestamp;
      ASSERT_EQ(out.size(), from_file[f].boxes.size());
      for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].id, from_file[f].boxes[i].id);
      ++f;
    }
  }
}

TEST(TrackSources, ExtraInMemorySamplesAreRefusedUnlessIgnored) {
  const auto frames = io::read_frames_meta(kData + "/frames_meta.json");
  DetectionSamples d;
  d.samples.emplace_back("not-a-sample", std::vector<Box>{});
  std::string meta;
  auto sink = [](const io::Frame&, std::span<const TrackOutput>) {};
  EXPECT_THROW(track_detection_samples(*preset("centerpoint"), d, "dets", frames, sink, {}, meta),
               InputError);
  TrackRunOptions ignore;
  ignore.ignore_extra_samples = true;
  const auto stats = track_detection_samples(*preset("centerpoint"), d, "dets", frames, sink, ignore, meta);
  EXPECT_EQ(stats.extra_samples, 1u);
  EXPECT_EQ(stats.frames_without_detections, frames.size());
}

TEST(TrackSources, BoxValueChecksAreSharedWithTheReader) {
  io::SubmissionReaderOptions options;
  io::SubmissionBox b;
  b.score = 0.5;
  b.rotation = {1.005, 0, 0, 0};
  EXPECT_EQ(io::check_box_values(b, options), "");
  EXPECT_EQ(b.rotation[0], 1.005);  // kept as read: the references write it back unchanged
  b.translation = {1e300, 0, 0};
  EXPECT_NE(io::check_box_values(b, options).find("beyond the float32 range"), std::string::npos);
  b.translation = {0, 0, 0};
  b.score = 1.5;
  EXPECT_NE(io::check_box_values(b, options).find("[0, 1]"), std::string::npos);
  b.score = 0.5;
  b.size = {1, -1, 1};
  EXPECT_EQ(io::check_box_values(b, options), "negative size");
  EXPECT_EQ(io::numeric_tracking_id("7.0", false, 7.0), io::numeric_tracking_id("7", true, 0.0));
  EXPECT_NE(io::numeric_tracking_id("7.5", false, 7.5), io::numeric_tracking_id("7", true, 0.0));
}

}  // namespace
}  // namespace scoretrack::tracking
