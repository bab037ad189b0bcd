#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fusion_test_support.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/fusion/first_source.hpp"
#include "scoretrack/fusion/fusion_runner.hpp"
#include "scoretrack/fusion/scene_fusion.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::fusion {
namespace {

using testing::camera;
using testing::lidar;

std::vector<io::Frame> two_scenes() {
  return {{"a0", 0.0, true}, {"a1", 0.5, false}, {"b0", 9.0, true}};
}

TEST(SceneFusion, MediansComeFromTheWholeSceneBeforeItsFirstFrameIsFused) {
  const auto frames = two_scenes();
  tracking::FusionConfig c = tracking::cbmot_fusion_preset();  // v 0.4 .. 1.9, weight 0.8, car gate 3
  std::vector<std::vector<TrackedBox>> got;
  SceneFusion stage(
      c, 500, frames,
      [&](std::size_t i, std::vector<SecondTracklet>& out) {
        out.clear();
        if (i == 0) out.push_back(camera(4.0, 0, 0.5, 1));
      },
      [&](const io::Frame&, std::span<const TrackedBox> b) { got.emplace_back(b.begin(), b.end()); });
  // Frame a0: a car at speed 4 (moving). If only a0's detections counted, the median would be 4 and
  // the factor 1 (gate 3 m, camera 4 m away: no match). With a1's slow detections the median is 1, so
  // the factor is clip(4^0.8 = 3.03) = 1.9 and the gate 5.7 m: matched (fusion.py 140-164).
  Box moving;
  moving.name = ObjectClass::car;
  moving.attribute = BoxAttribute::vehicle_moving;
  moving.velocity = {4, 0};
  Box slow = moving;
  slow.velocity = {1, 0};
  const std::vector<Box> d0{moving}, d1{slow, slow};
  stage.add_frame(0, {lidar(0, 0, 0.6, 1, ObjectClass::car, {4, 0}, BoxAttribute::vehicle_moving)}, d0);
  EXPECT_TRUE(got.empty());  // nothing is fused before the scene is complete
  stage.add_frame(1, {}, d1);
  stage.add_frame(2, {}, {});
  stage.finish();
  ASSERT_EQ(got.size(), 3u);
  ASSERT_EQ(got[0].size(), 1u);
  EXPECT_DOUBLE_EQ(got[0][0].box.score, 0.8);
}

TEST(SceneFusion, WritesOnlyWritableBoxesWithIdsUniqueInTheFile) {
  const auto frames = two_scenes();
  std::vector<std::vector<TrackedBox>> got;
  SceneFusion stage(
      tracking::cbmot_fusion_preset(), 500, frames,
      [&](std::size_t, std::vector<SecondTracklet>& out) { out.clear(); },
      [&](const io::Frame&, std::span<const TrackedBox> b) { got.emplace_back(b.begin(), b.end()); });
  auto hidden = lidar(10, 0, 0.9, 2);
  hidden.writable = false;  // e.g. a coasting tracklet (active 0 < min_hits): fused, but not written
  stage.add_frame(0, {lidar(0, 0, 0.9, 1), hidden}, {});
  stage.add_frame(1, {lidar(0, 0, 0.9, 1)}, {});
  stage.add_frame(2, {lidar(0, 0, 0.9, 1)}, {});  // a new scene: common id 1 again
  stage.finish();
  ASSERT_EQ(got[0].size(), 1u);
  EXPECT_EQ(got[0][0].id, got[1][0].id);
  EXPECT_NE(got[0][0].id, got[2][0].id);
  EXPECT_EQ(stage.stats().tracks, 2u);
}

TEST(SceneFusion, KeepsTheHighestScoresOverTheBoxLimit) {
  const std::vector<io::Frame> frames{{"a0", 0.0, true}};
  std::vector<TrackedBox> got;
  SceneFusion stage(
      tracking::cbmot_fusion_preset(), 2, frames,
      [&](std::size_t, std::vector<SecondTracklet>& out) { out.clear(); },
      [&](const io::Frame&, std::span<const TrackedBox> b) { got.assign(b.begin(), b.end()); });
  stage.add_frame(0, {lidar(0, 0, 0.5, 1), lidar(10, 0, 0.9, 2), lidar(20, 0, 0.7, 3)}, {});
  stage.finish();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].box.translation[0], 10.0);
  EXPECT_EQ(got[1].box.translation[0], 20.0);
}

TEST(TrackletSource, HandsTheWholeTrackletListIncludingCoastingOnesToTheFusion) {
  // main.py 227: tracks1 = deepcopy(outputs), the tracker's whole `ret`; the min_hits filter (239) comes
  // after the fusion. A coasting tracklet (active 0 with active_th 1.0, tracker.py 400-403) is fused but
  // not written, and its centre has moved forward (tracker.py 404-408).
  TrackletSource source(*tracking::preset("cbmot-score"));
  Box car;
  car.name = ObjectClass::car;
  car.velocity = {2, 0};
  car.score = 0.9;
  Box cone;
  cone.name = ObjectClass::traffic_cone;
  cone.translation = {100, 0, 0};
  cone.score = 0.5;
  Box moved = car;
  moved.translation = {1, 0, 0};
  const std::vector<Box> f0{car}, f1{moved}, f2{cone};
  const auto t0 = source.step({"a0", 0.0, true}, f0).tracklets;
  ASSERT_EQ(t0.size(), 1u);
  EXPECT_TRUE(t0[0].writable);
  (void)source.step({"a1", 0.5, false}, f1);  // matched: offset -v x 0.5 s = -1 m
  const auto t2 = source.step({"a2", 1.0, false}, f2).tracklets;
  ASSERT_EQ(t2.size(), 2u);      // the newborn cone first, then the coasting car
  EXPECT_FALSE(t2[0].writable);  // a cone is tracked but not an output class
  EXPECT_FALSE(t2[1].writable);
  EXPECT_EQ(t2[1].ct[0], 2.0);
  EXPECT_EQ(t2[1].box.translation[0], 1.0);
  EXPECT_DOUBLE_EQ(t2[1].box.score, 1 - 0.1 * 0.3 - 0.2);  // matched 0.97, then decayed by 0.2
}

TEST(FusionConfig, PresetIsResultsShLine4AndDefaultsAreMainPys) {
  const auto p = tracking::preset("cbmot-fusion");
  ASSERT_TRUE(p && p->fusion);
  EXPECT_TRUE(p->fusion->star);
  EXPECT_EQ(p->decay, 0.2);
  EXPECT_EQ(p->max_age, 40);
  const tracking::FusionConfig d;  // main.py 65-77
  EXPECT_EQ(d.decay1, 0.2);
  EXPECT_EQ(d.decay2, 0.4);
  EXPECT_FALSE(d.star);
  EXPECT_EQ(d.v_min, 0.4);
  EXPECT_EQ(d.v_max, 1.9);
  EXPECT_EQ(d.v_weight, 0.8);
  EXPECT_FALSE(tracking::preset("cbmot-score")->fusion);
}

TEST(FusionConfig, KeysAreSettableAndCheckedAndRoundTrip) {
  auto c = *tracking::preset("cbmot-fusion");
  tracking::set_parameter(c, "fusion.decay2", "0.3");
  tracking::set_parameter(c, "fusion.max_distance.car", "2.5");
  tracking::set_parameter(c, "fusion.method", "union-max");
  EXPECT_EQ(c.fusion->decay2, 0.3);
  EXPECT_EQ(c.fusion->max_distance[class_index(ObjectClass::car)], 2.5);
  EXPECT_EQ(c.fusion->method, tracking::FusionMethodKind::union_max);
  EXPECT_THROW(tracking::set_parameter(c, "fusion.decay3", "0.3"), ConfigError);
  EXPECT_THROW(tracking::set_parameter(c, "fusion.v_max", "-1"), ConfigError);
  const auto back = tracking::apply_config_json({}, tracking::to_json(c), "dump");
  EXPECT_EQ(tracking::to_json(back), tracking::to_json(c));
}

}  // namespace
}  // namespace scoretrack::fusion
