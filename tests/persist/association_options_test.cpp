// The association options beyond the paper's rule: the 3-D second-chance gate, the position refined from
// every observation and the merging of overlapping objects.
#include <gtest/gtest.h>

#include "persist_test_support.hpp"
#include "scoretrack/persist/box_overlap_3d.hpp"
#include "scoretrack/persist/object_integrity_score.hpp"
#include "scoretrack/persist/object_map.hpp"
#include "scoretrack/persist/object_merging.hpp"
#include "scoretrack/persist/position_estimate.hpp"
#include "scoretrack/persist/second_chance_gate.hpp"

namespace scoretrack::persist {
namespace {

using testing::add_detection;
using testing::make_frame;
using testing::translation_pose;

const Eigen::Vector3d kChairSize(0.5, 0.5, 0.9);

// Frame 0 sees a chair at x = 0, frame 1 the same chair 0.2 m to the side: 2-D IoU 0.43, under the gate;
// 3-D IoU 0.43 and relative centre distance 0.4.
std::vector<OisFrame> shifted_views(double s_poc_second = 0.5) {
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity(), 0.0);
  add_detection(f0, {0, 0, 3.0}, kChairSize, "chair", 0.9, 2.9);
  OisFrame f1 = make_frame(Eigen::Isometry3d::Identity(), 0.1);
  add_detection(f1, {0.2, 0, 3.0}, kChairSize, "couch", s_poc_second, 2.9);
  return {f0, f1};
}

TEST(SecondChanceGate, OffByDefault) {
  ObjectMap map{OisConfig{}};
  for (std::size_t f = 0; const auto& frame : shifted_views()) map.integrate(frame, f++);
  EXPECT_EQ(map.objects().size(), 2u);
}

TEST(SecondChanceGate, A3dIouAboveTheThresholdIsTheSameObject) {
  OisConfig c;
  c.gate_3d = Gate3d::iou;
  c.gate_3d_min_iou = 0.4;
  ObjectMap map{c};
  const auto frames = shifted_views();
  map.integrate(frames[0], 0);
  const FrameAssociations log = map.integrate(frames[1], 1);
  ASSERT_EQ(map.objects().size(), 1u);
  EXPECT_TRUE(log.associations[0].gate_3d);
  EXPECT_EQ(log.associations[0].action, AssociationAction::kept);
  EXPECT_LT(log.associations[0].iou, c.iou_threshold);
  EXPECT_EQ(map.objects()[0].label, "chair");
  EXPECT_EQ(map.objects()[0].latest_label, "couch");
  c.gate_3d_min_iou = 0.43;  // just above the 3-D IoU of 3 / 7
  ObjectMap strict{c};
  strict.integrate(frames[0], 0);
  strict.integrate(frames[1], 1);
  EXPECT_EQ(strict.objects().size(), 2u);
}

TEST(SecondChanceGate, CentreDistanceRelativeToTheExtents) {
  OisConfig c;
  c.gate_3d = Gate3d::centre_distance;
  c.gate_3d_max_distance = 0.45;  // the shift is 0.2 / 0.5 = 0.4
  ObjectMap map{c};
  const auto frames = shifted_views();
  map.integrate(frames[0], 0);
  EXPECT_TRUE(map.integrate(frames[1], 1).associations[0].gate_3d);
  EXPECT_EQ(map.objects().size(), 1u);
  c.gate_3d_max_distance = 0.35;
  ObjectMap tight{c};
  tight.integrate(frames[0], 0);
  tight.integrate(frames[1], 1);
  EXPECT_EQ(tight.objects().size(), 2u);
}

TEST(SecondChanceGate, PicksTheBestPassingCandidateAndOnlyVisibleOnes) {
  OisConfig c;
  c.gate_3d = Gate3d::iou;
  c.gate_3d_min_iou = 0.1;
  const WorldBox det{{0, 0, 0}, {1, 1, 1}};
  const std::vector<GateCandidate> candidates{
      {7, {{0.6, 0, 0}, {1, 1, 1}}}, {3, {{0.2, 0, 0}, {1, 1, 1}}}, {9, {{0.2, 0, 0}, {1, 1, 1}}}};
  EXPECT_EQ(second_chance_match(c, det, candidates), 3u);  // highest IoU; the nearer (earlier) on ties
  c.gate_3d_min_iou = 0.9;
  EXPECT_EQ(second_chance_match(c, det, candidates), std::nullopt);
  c.gate_3d = Gate3d::centre_distance;
  EXPECT_EQ(second_chance_match(c, det, candidates), 3u);
  c.gate_3d = Gate3d::off;
  EXPECT_EQ(second_chance_match(c, det, candidates), std::nullopt);
  // A stored object behind the camera is no candidate even when the boxes overlap in 3-D.
  c.gate_3d = Gate3d::iou;
  c.gate_3d_min_iou = 0.05;
  ObjectMap map{c};
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity());
  add_detection(f0, {0, 0, 0.5}, {0.3, 0.3, 0.3}, "box", 0.9, 0.4);
  map.integrate(f0, 0);
  // Drove up to it: the stored box (camera z -0.35 to -0.05) is behind the near plane, while a large
  // detection box reaching behind the camera overlaps it in 3-D (IoU 0.059).
  OisFrame f1 = make_frame(translation_pose({0, 0, 0.7}), 1.0);
  OisDetection d = f0.detections[0];
  d.centroid = {0, 0, 0.1};
  d.extent = {0.6, 0.6, 0.6};
  ASSERT_GT(iou_3d({{0, 0, 0.8}, d.extent}, map.objects()[0].world), 0.05);
  f1.detections.push_back(d);
  const FrameAssociations log = map.integrate(f1, 1);
  EXPECT_EQ(log.associations[0].projected, 0u);
  EXPECT_EQ(log.associations[0].action, AssociationAction::created);
}

TEST(PositionEstimate, ScoreWeightedMeanOfCentreAndExtent) {
  PositionEstimate e;
  e.add({{0, 0, 0}, {1, 1, 1}}, 0.75);
  e.add({{4, 0, 0}, {2, 1, 1}}, 0.25);
  const WorldBox m = e.mean();
  EXPECT_TRUE(m.center.isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(m.extent.isApprox(Eigen::Vector3d(1.25, 1, 1)));
  PositionEstimate zero;
  zero.add({{2, 0, 0}, {1, 1, 1}}, 0.0);  // S_obj 0 still counts (a floor weight)
  EXPECT_TRUE(zero.mean().center.isApprox(Eigen::Vector3d(2, 0, 0)));
  EXPECT_EQ(stored_box(PositionUpdate::best_observation, {{9, 9, 9}, {1, 1, 1}}, e).center,
            Eigen::Vector3d(9, 9, 9));
}

TEST(PositionEstimate, RefinedBoxMovesWhileLabelAndScoreFollowThePaper) {
  OisConfig c;
  c.position_update = PositionUpdate::weighted_mean;
  ObjectMap map{c};
  ObjectMap paper{OisConfig{}};
  // Three views of one chair with centroids 3 cm apart; the best S_obj is the first.
  const double xs[] = {0.0, 0.03, -0.03};
  const double scores[] = {0.95, 0.6, 0.7};
  for (std::size_t i = 0; i < 3; ++i) {
    OisFrame f = make_frame(Eigen::Isometry3d::Identity(), 0.1 * double(i));
    add_detection(f, {xs[i], 0, 3.0}, kChairSize, i ? "couch" : "chair", scores[i], 2.9);
    map.integrate(f, i);
    paper.integrate(f, i);
  }
  ASSERT_EQ(map.objects().size(), 1u);
  const ObjectRecord& r = map.objects()[0];
  const ObjectRecord& p = paper.objects()[0];
  EXPECT_EQ(r.label, p.label);
  EXPECT_EQ(r.s_obj, p.s_obj);
  EXPECT_EQ(r.last_update_frame, p.last_update_frame);
  EXPECT_EQ(r.best_world.center, p.world.center);
  double w = 0, x = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double s = object_integrity_score(scores[i], 2.9, c);
    w += s, x += s * xs[i];
  }
  EXPECT_NEAR(r.world.center.x(), x / w, 1e-12);
  EXPECT_NEAR(r.world.center.z(), 3.0, 1e-12);
}

TEST(ObjectMerging, OverlappingObjectsAreMergedIntoTheHigherScore) {
  OisConfig c;
  c.merge_overlapping = true;
  c.merge_min_iou = 0.3;
  ObjectMap map{c};
  const auto frames = shifted_views(0.99);  // the second view has the higher S_obj
  map.integrate(frames[0], 0);
  const FrameAssociations log = map.integrate(frames[1], 1);
  ASSERT_EQ(log.associations[0].action, AssociationAction::created);
  ASSERT_EQ(log.merges.size(), 1u);
  EXPECT_EQ(log.merges[0].absorbed, 0u);
  EXPECT_EQ(log.merges[0].into, 1u);
  EXPECT_NEAR(log.merges[0].iou_3d, 0.3 / 0.7, 1e-12);
  EXPECT_EQ(map.live_ids(), std::vector<std::uint32_t>{1});
  EXPECT_EQ(map.resolve(0), 1u);
  const ObjectRecord& r = map.objects()[1];
  EXPECT_EQ(r.label, "couch");
  EXPECT_EQ(r.frames_seen, 2u);
  EXPECT_EQ(r.first_seen_frame, 0u);
  EXPECT_EQ(r.last_seen_frame, 1u);
  EXPECT_EQ(map.objects()[0].merged_into, 1u);
  // The survivor is found again through the index, the absorbed one is not.
  OisFrame f2 = make_frame(Eigen::Isometry3d::Identity(), 0.2);
  add_detection(f2, {0.0, 0, 3.0}, kChairSize, "chair", 0.5, 2.9);
  const FrameAssociations log2 = map.integrate(f2, 2);
  EXPECT_EQ(log2.associations[0].candidates, 1u);
}

TEST(ObjectMerging, TheLowerScoreIsAbsorbedAndAThresholdAboveTheOverlapKeepsBoth) {
  OisConfig c;
  c.merge_overlapping = true;
  ObjectMap map{c};
  const auto frames = shifted_views(0.5);
  map.integrate(frames[0], 0);
  const FrameAssociations log = map.integrate(frames[1], 1);
  ASSERT_EQ(log.merges.size(), 1u);
  EXPECT_EQ(log.merges[0].into, 0u);
  EXPECT_EQ(map.objects()[0].label, "chair");
  EXPECT_EQ(map.objects()[0].latest_label, "couch");
  c.merge_min_iou = 0.5;
  ObjectMap high{c};
  high.integrate(frames[0], 0);
  EXPECT_TRUE(high.integrate(frames[1], 1).merges.empty());
  EXPECT_EQ(high.live_ids().size(), 2u);
}

TEST(ObjectMerging, TwoDetectionsOfOneFrameAreNeverMerged) {
  OisConfig c;
  c.merge_overlapping = true;
  ObjectMap map{c};
  OisFrame f = make_frame(Eigen::Isometry3d::Identity());
  add_detection(f, {0, 0, 3.0}, kChairSize, "chair", 0.9, 2.9);
  add_detection(f, {0.2, 0, 3.0}, kChairSize, "chair", 0.9, 2.9);
  EXPECT_TRUE(map.integrate(f, 0).merges.empty());
  EXPECT_EQ(map.live_ids().size(), 2u);
}

TEST(ObjectMerging, AMinimumExtentLetsThinBoxesUnderNoiseOverlap) {
  // A tv 10 cm deep, seen twice with the centroid 12 cm apart in depth: its boxes do not touch.
  const Eigen::Vector3d tv(0.9, 0.55, 0.1);
  OisConfig c;
  c.merge_overlapping = true;
  c.merge_min_iou = 0.1;
  const auto two_views = [&](ObjectMap& map) {
    OisFrame f0 = make_frame(Eigen::Isometry3d::Identity(), 0.0);
    add_detection(f0, {0, 0, 3.0}, tv, "tv", 0.9, 2.9);
    map.integrate(f0, 0);
    OisFrame f1 = make_frame(Eigen::Isometry3d::Identity(), 0.1);
    add_detection(f1, {0, 0.1, 3.12}, tv, "tv", 0.8, 3.0);  // 2-D IoU 0.67: a new object
    return map.integrate(f1, 1);
  };
  ObjectMap plain{c};
  EXPECT_TRUE(two_views(plain).merges.empty());
  EXPECT_EQ(plain.live_ids().size(), 2u);
  c.overlap_min_extent = 0.3;  // depth edges taken as 0.3 m: 3-D IoU 0.18 / 0.42 x (0.45 / 0.55)
  ObjectMap thick{c};
  const FrameAssociations log = two_views(thick);
  ASSERT_EQ(log.merges.size(), 1u);
  EXPECT_GT(log.merges[0].iou_3d, 0.1);
  EXPECT_EQ(thick.live_ids().size(), 1u);
  EXPECT_EQ(with_min_extent({{0, 0, 0}, tv}, 0.3).extent, Eigen::Vector3d(0.9, 0.55, 0.3));
}

TEST(ObjectMerging, SurvivorByScoreThenId) {
  ObjectRecord a, b;
  a.id = 4, b.id = 2;
  a.s_obj = b.s_obj = 0.5;
  EXPECT_EQ(merge_survivor(a, b), 2u);
  a.s_obj = 0.6;
  EXPECT_EQ(merge_survivor(a, b), 4u);
}

}  // namespace
}  // namespace scoretrack::persist
