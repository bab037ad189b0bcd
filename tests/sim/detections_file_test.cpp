// detections.json must look like CenterPoint's output and frames_meta.json like its save_first_frame.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/sim/detector.hpp"
#include "scoretrack/sim/model_params.hpp"
#include "scoretrack/sim/simulate.hpp"
#include "sim_test_support.hpp"

namespace scoretrack::sim {
namespace {

using nlohmann::json;

class DetectionsFile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(testing::fresh_dir("dets"));
    auto o = testing::small_options(*dir_, 21);
    o.scenes = 4;
    o.boxes_per_sample = kLimit;
    simulate(o);
    detections_ = new json(testing::read_json(*dir_ / "detections.json"));
    frames_ = new json(testing::read_json(*dir_ / "frames_meta.json"));
    samples_ = new json(testing::read_json(*dir_ / "v1.0-trainval" / "sample.json"));
  }
  static void TearDownTestSuite() {
    delete detections_;
    delete frames_;
    delete samples_;
    delete dir_;
  }
  static constexpr std::size_t kLimit = 150;
  static inline std::filesystem::path* dir_ = nullptr;
  static inline json *detections_ = nullptr, *frames_ = nullptr, *samples_ = nullptr;
};

TEST_F(DetectionsFile, CoversExactlyTheSamplesAndCarriesMeta) {
  std::set<std::string> sample_tokens, result_tokens;
  for (const auto& s : *samples_) sample_tokens.insert(s["token"].get<std::string>());
  for (const auto& [token, boxes] : (*detections_)["results"].items()) result_tokens.insert(token);
  EXPECT_EQ(sample_tokens, result_tokens);
  const auto& meta = (*detections_)["meta"];
  EXPECT_EQ(meta["use_lidar"], true);
  for (const char* f : {"use_camera", "use_radar", "use_map", "use_external"}) EXPECT_EQ(meta[f], false) << f;
}

TEST_F(DetectionsFile, BoxesAreOrderedAsCenterPointEmitsThem) {
  // Heads in task order, descending score inside each head, at most kLimit per sample.
  std::set<std::string> classes;
  std::size_t full_samples = 0;
  for (const auto& [token, boxes] : (*detections_)["results"].items()) {
    ASSERT_LE(boxes.size(), kLimit);
    if (boxes.size() == kLimit) ++full_samples;
    std::size_t head = 0;
    double last_score = 2.0;
    for (const auto& b : boxes) {
      const auto cls = parse_class(b["detection_name"].get<std::string>());
      ASSERT_TRUE(cls.has_value());
      classes.insert(b["detection_name"]);
      const std::size_t h = centerpoint_head(*cls);
      ASSERT_GE(h, head) << "head order broken in " << token;
      if (h != head) last_score = 2.0;
      head = h;
      const double score = b["detection_score"];
      EXPECT_LE(score, last_score);
      EXPECT_GE(score, 0.1);
      last_score = score;
      EXPECT_EQ(b["sample_token"], token);
    }
  }
  EXPECT_EQ(classes.size(), kNumDetectionClasses);
  EXPECT_GT(full_samples, 0u);
}

TEST_F(DetectionsFile, BoxFieldsAreWellFormed) {
  std::size_t confident = 0, total = 0;
  for (const auto& [token, boxes] : (*detections_)["results"].items()) {
    for (const auto& b : boxes) {
      ++total;
      ASSERT_EQ(b["translation"].size(), 3u);
      ASSERT_EQ(b["size"].size(), 3u);
      ASSERT_EQ(b["rotation"].size(), 4u);
      ASSERT_EQ(b["velocity"].size(), 2u);
      for (const auto& s : b["size"]) {
        EXPECT_GT(s.get<double>(), 0.0);
        // float32 values, as CenterPoint writes them (this once broke under -O2 only).
        EXPECT_EQ(static_cast<double>(static_cast<float>(s.get<double>())), s.get<double>());
      }
      const auto& q = b["rotation"];
      EXPECT_EQ(q[1].get<double>(), 0.0);
      EXPECT_EQ(q[2].get<double>(), 0.0);
      EXPECT_NEAR(std::hypot(q[0].get<double>(), q[3].get<double>()), 1.0, 1e-12);
      const auto cls = *parse_class(b["detection_name"].get<std::string>());
      const Vec2 v{b["velocity"][0].get<double>(), b["velocity"][1].get<double>()};
      EXPECT_EQ(b["attribute_name"].get<std::string>(), centerpoint_attribute(cls, v));
      EXPECT_FALSE(b.contains("num_pts"));
      if (b["detection_score"].get<double>() > 0.5) ++confident;
    }
  }
  EXPECT_GT(confident, 0u);
  EXPECT_GT(total - confident, confident) << "a long tail of low scores is expected";
}

TEST_F(DetectionsFile, FramesMetaFollowsTheSampleTableWithExactTimestamps) {
  const auto& frames = (*frames_)["frames"];
  ASSERT_EQ(frames.size(), samples_->size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& s = (*samples_)[i];
    EXPECT_EQ(frames[i]["token"], s["token"]);
    EXPECT_EQ(frames[i]["first"].get<bool>(), s["prev"].get<std::string>().empty());
    // Parsing the written text must give back exactly DB microseconds * 1e-6.
    EXPECT_EQ(frames[i]["timestamp"].get<double>(),
              static_cast<double>(s["timestamp"].get<std::int64_t>()) * 1e-6);
  }
}

TEST(CenterPointAttribute, FollowsTheSpeedHeuristic) {
  EXPECT_EQ(centerpoint_attribute(ObjectClass::car, {1.0, 0.0}), "vehicle.moving");
  EXPECT_EQ(centerpoint_attribute(ObjectClass::car, {0.1, 0.1}), "vehicle.parked");
  EXPECT_EQ(centerpoint_attribute(ObjectClass::bus, {0.1, 0.0}), "vehicle.stopped");
  EXPECT_EQ(centerpoint_attribute(ObjectClass::bicycle, {0.0, 0.5}), "cycle.with_rider");
  EXPECT_EQ(centerpoint_attribute(ObjectClass::motorcycle, {0.0, 0.0}), "cycle.without_rider");
  EXPECT_EQ(centerpoint_attribute(ObjectClass::pedestrian, {0.0, 0.0}), "pedestrian.standing");
  EXPECT_EQ(centerpoint_attribute(ObjectClass::pedestrian, {1.0, 0.0}), "pedestrian.moving");
  EXPECT_EQ(centerpoint_attribute(ObjectClass::barrier, {0.0, 0.0}), "cycle.with_rider");
  EXPECT_EQ(centerpoint_attribute(ObjectClass::traffic_cone, {3.0, 0.0}), "cycle.with_rider");
}

}  // namespace
}  // namespace scoretrack::sim
