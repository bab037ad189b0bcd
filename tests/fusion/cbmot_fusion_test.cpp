// CBMOT's Fusion.fuse on hand-computed frames; each test names the lines of fusion.py / main.py it mirrors.
#include <gtest/gtest.h>

#include "fusion_test_support.hpp"
#include "scoretrack/fusion/common_id_log.hpp"
#include "scoretrack/fusion/fusion_method.hpp"

namespace scoretrack::fusion {
namespace {

using testing::camera;
using testing::lidar;

tracking::FusionConfig line4() {
  tracking::FusionConfig c = tracking::cbmot_fusion_preset();
  c.v_min = c.v_max = 1.0;  // unscaled gates in these frames
  return c;
}

std::vector<FusedBox> fuse(FusionMethod& m, const std::vector<FirstTracklet>& a,
                           const std::vector<SecondTracklet>& b) {
  SpeedMedians medians;
  medians.finish();
  std::vector<FusedBox> out;
  m.fuse({a, b, &medians}, out);
  return out;
}

TEST(CbmotFusion, MatchedPairTakesTheLidarBoxAndTheMultiplicationScore) {
  auto m = make_cbmot_fusion(line4());
  m->reset_scene();
  const auto out = fuse(*m, {lidar(0, 0, 0.6, 7)}, {camera(1, 0, 0.5, 3)});
  ASSERT_EQ(out.size(), 1u);
  // fusion.py 205 + 217: a copy of the lidar tracklet, score 1 - (1 - 0.6)(1 - 0.5) = 0.8 (star: no decay).
  EXPECT_DOUBLE_EQ(out[0].box.score, 0.8);
  EXPECT_EQ(out[0].box.translation[0], 0.0);
  EXPECT_EQ(out[0].box.size[1], 4.0);
  EXPECT_EQ(out[0].box.velocity[0], 0.0);
  EXPECT_EQ(out[0].id, 1);  // fusion.py 238-241: both ids new -> common id 1
}

TEST(CbmotFusion, WithoutStarTheDecaysApplyToMatchedPairsToo) {
  tracking::FusionConfig c = line4();
  c.star = false;  // fusion.py 212-214 (main.py's default --star is False)
  auto m = make_cbmot_fusion(c);
  m->reset_scene();
  const auto out = fuse(*m, {lidar(0, 0, 0.6, 7)}, {camera(1, 0, 0.5, 3)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].box.score, 1 - (1 - 0.4) * (1 - 0.1));  // 0.46
}

TEST(CbmotFusion, UnmatchedTrackletsLoseTheirDecayAndAreDroppedBelowTheThreshold) {
  auto m = make_cbmot_fusion(line4());  // decay1 0.2, decay2 0.4, del_th 0
  m->reset_scene();
  const auto out = fuse(*m, {lidar(0, 0, 0.5, 1), lidar(50, 0, 0.15, 2), lidar(60, 0, 0.2, 3)},
                        {camera(100, 0, 0.9, 1), camera(200, 0, 0.3, 2), camera(300, 0, 0.4, 3)});
  // fusion.py 272-275 and 297-300: s - decay, dropped if < del_th (strict: 0.2 - 0.2 = 0 stays).
  ASSERT_EQ(out.size(), 4u);
  EXPECT_DOUBLE_EQ(out[0].box.score, 0.3);
  EXPECT_DOUBLE_EQ(out[1].box.score, 0.0);
  EXPECT_EQ(out[1].box.translation[0], 60.0);
  EXPECT_DOUBLE_EQ(out[2].box.score, 0.5);  // camera 0.9 - 0.4
  EXPECT_EQ(out[2].box.translation[0], 100.0);
  EXPECT_DOUBLE_EQ(out[3].box.score, 0.4 - 0.4);
  // fusion.py 280 and 305: each new id gets the next common id in output order.
  EXPECT_EQ(out[0].id, 1);
  EXPECT_EQ(out[1].id, 2);
  EXPECT_EQ(out[2].id, 3);
  EXPECT_EQ(out[3].id, 4);
}

TEST(CbmotFusion, UnmatchedCameraBoxesWriteTheirDetectionName) {
  // fusion.py 81 matches on the camera's tracking_name; main.py 263 writes item['detection_name'].
  auto m = make_cbmot_fusion(line4());
  m->reset_scene();
  SecondTracklet t = camera(0, 0, 0.9, 1, ObjectClass::truck);
  t.written_class = ObjectClass::car;
  const auto out = fuse(*m, {lidar(0, 0, 0.6, 1)}, {t});
  ASSERT_EQ(out.size(), 2u);  // not matched: tracking_name truck vs lidar car
  EXPECT_EQ(out[1].box.name, ObjectClass::car);
  EXPECT_EQ(out[1].box.velocity[0], 9.0);  // the camera's own box and velocity
}

TEST(CbmotFusion, AMatchedPairBelowTheThresholdDropsBothBoxes) {
  tracking::FusionConfig c = line4();
  c.deletion_threshold = 0.9;
  auto m = make_cbmot_fusion(c);
  m->reset_scene();
  // fusion.py 222 skips the pair before the id log; 293 skips the matched camera tracklet anyway.
  const auto out = fuse(*m, {lidar(0, 0, 0.6, 1)}, {camera(1, 0, 0.5, 1)});
  EXPECT_TRUE(out.empty());
}

TEST(CbmotFusion, IdLogFollowsTheFirstSourceAndNeverMergesTwoKnownIds) {
  auto m = make_cbmot_fusion(line4());
  m->reset_scene();
  // Frame 1: lidar 1 with camera 10 (common 1); lidar 2 alone (common 2); camera 20 alone (common 3).
  auto f1 = fuse(*m, {lidar(0, 0, 0.6, 1), lidar(50, 0, 0.6, 2)},
                 {camera(0.5, 0, 0.6, 10), camera(90, 0, 0.6, 20)});
  ASSERT_EQ(f1.size(), 3u);
  EXPECT_EQ(f1[0].id, 1);
  EXPECT_EQ(f1[1].id, 2);
  EXPECT_EQ(f1[2].id, 3);
  // Frame 2: lidar 2 now matches camera 10: both known with different common ids. CBMOT's "take the older
  // id" assigns into boolean-mask copies (fusion.py 257-261): nothing changes, the output keeps lidar 2's
  // id 2 (fusion.py 264). Lidar 3 (new) matches camera 20 (known): it adopts common id 3 (fusion.py 249-251).
  auto f2 = fuse(*m, {lidar(50, 0, 0.6, 2), lidar(90, 0, 0.6, 3)},
                 {camera(50.5, 0, 0.6, 10), camera(90.5, 0, 0.6, 20)});
  ASSERT_EQ(f2.size(), 2u);
  EXPECT_EQ(f2[0].id, 2);
  EXPECT_EQ(f2[1].id, 3);
  // Frame 3: camera 10 alone again still maps to common 1, and lidar 1 alone too: two boxes of one frame
  // with the same output id when the sources disagree (lidar 1 and camera 10 are far apart now).
  auto f3 = fuse(*m, {lidar(0, 0, 0.6, 1)}, {camera(30, 0, 0.6, 10)});
  ASSERT_EQ(f3.size(), 2u);
  EXPECT_EQ(f3[0].id, 1);
  EXPECT_EQ(f3[1].id, 1);
}

TEST(CbmotFusion, AnIdOfMinusOneIsKnownFromTheStart) {
  // fusion.py 126: the log starts as np.zeros((2, 3)) - 1, rows [-1, -1, -1].
  CommonIdLog log;
  EXPECT_EQ(log.unmatched(Source::second, -1), -1);
  EXPECT_EQ(log.unmatched(Source::second, 5), 1);
  EXPECT_EQ(log.matched(-1, 7), -1);  // the camera id 7 is logged with common id -1
  EXPECT_EQ(log.find(Source::second, 7)->common, -1);
}

TEST(CbmotFusion, ScenesRestartTheIdCounter) {
  auto m = make_cbmot_fusion(line4());
  m->reset_scene();
  (void)fuse(*m, {lidar(0, 0, 0.6, 1), lidar(50, 0, 0.6, 2)}, {});
  m->reset_scene();  // main.py 204
  const auto out = fuse(*m, {lidar(0, 0, 0.6, 9)}, {});
  EXPECT_EQ(out[0].id, 1);
}

TEST(UnionMaxFusion, KeepsEverythingWithTheHigherScoreOfAPair) {
  auto m = make_union_max_fusion(line4());
  m->reset_scene();
  const auto out =
      fuse(*m, {lidar(0, 0, 0.6, 1), lidar(50, 0, 0.1, 2)}, {camera(1, 0, 0.7, 1), camera(90, 0, 0.05, 2)});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_DOUBLE_EQ(out[0].box.score, 0.7);
  EXPECT_EQ(out[0].box.translation[0], 0.0);  // the first source's box
  EXPECT_DOUBLE_EQ(out[1].box.score, 0.1);    // no decay
  EXPECT_DOUBLE_EQ(out[2].box.score, 0.05);
}

TEST(IntersectionFusion, WritesOnlyMatchedPairs) {
  auto m = make_intersection_fusion(line4());
  m->reset_scene();
  const auto out =
      fuse(*m, {lidar(0, 0, 0.6, 1), lidar(50, 0, 0.9, 2)}, {camera(1, 0, 0.7, 1), camera(90, 0, 0.8, 2)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].box.score, 0.7);
}

}  // namespace
}  // namespace scoretrack::fusion
