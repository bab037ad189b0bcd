#include "scoretrack/persist/object_map.hpp"

#include <gtest/gtest.h>

#include "persist_test_support.hpp"
#include "scoretrack/persist/object_integrity_score.hpp"

namespace scoretrack::persist {
namespace {

using testing::add_detection;
using testing::make_frame;
using testing::translation_pose;

const Eigen::Vector3d kChairSize(0.5, 0.5, 0.9);

TEST(ObjectMap, FirstDetectionCreatesAnObjectWithItsScore) {
  ObjectMap map{OisConfig{}};
  OisFrame f = make_frame(Eigen::Isometry3d::Identity(), 1.5);
  add_detection(f, {0.2, 0.1, 2.5}, kChairSize, "chair", 0.9, 2.4);
  const FrameAssociations log = map.integrate(f, 0);
  ASSERT_EQ(map.objects().size(), 1u);
  const ObjectRecord& r = map.objects()[0];
  EXPECT_EQ(r.label, "chair");
  EXPECT_DOUBLE_EQ(r.s_obj, object_integrity_score(0.9, 2.4, OisConfig{}));
  EXPECT_TRUE(r.world.center.isApprox(Eigen::Vector3d(0.2, 0.1, 2.5)));
  EXPECT_EQ(r.frames_seen, 1u);
  EXPECT_EQ(r.last_update_timestamp, 1.5);
  ASSERT_EQ(log.associations.size(), 1u);
  EXPECT_EQ(log.associations[0].action, AssociationAction::created);
}

TEST(ObjectMap, HigherScoreReplacesTheRecord) {
  ObjectMap map{OisConfig{}};
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity(), 0.0);
  add_detection(f0, {0, 0, 2.0}, kChairSize, "couch", 0.6, 1.5);  // S_obj 0.24 + 0.6 * 0.318
  map.integrate(f0, 0);
  // One metre back: the same chair seen from farther away, a better observation.
  OisFrame f1 = make_frame(translation_pose({0, 0, -1}), 0.1);
  add_detection(f1, {0.01, 0, 3.0}, kChairSize, "chair", 0.9, 2.9);
  const FrameAssociations log = map.integrate(f1, 1);
  ASSERT_EQ(map.objects().size(), 1u);
  ASSERT_EQ(log.associations[0].action, AssociationAction::replaced);
  EXPECT_GT(log.associations[0].iou, 0.7);
  const ObjectRecord& r = map.objects()[0];
  EXPECT_EQ(r.label, "chair");
  EXPECT_DOUBLE_EQ(r.s_obj, object_integrity_score(0.9, 2.9, OisConfig{}));
  EXPECT_TRUE(r.world.center.isApprox(Eigen::Vector3d(0.01, 0, 2.0)));
  EXPECT_EQ(r.frames_seen, 2u);
  EXPECT_EQ(r.last_update_frame, 1u);
  EXPECT_EQ(r.last_update_timestamp, 0.1);
}

TEST(ObjectMap, LowerScoreNeverOverwritesTheRecord) {
  ObjectMap map{OisConfig{}};
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity(), 0.0);
  add_detection(f0, {0, 0, 3.0}, kChairSize, "chair", 0.8, 2.9);
  map.integrate(f0, 0);
  const ObjectRecord before = map.objects()[0];
  // Close-range views with confident but wrong labels: lower S_obj because of the depth term.
  for (std::size_t i = 1; i <= 5; ++i) {
    OisFrame f = make_frame(translation_pose({0, 0, 0.4 * double(i)}), 0.1 * double(i));
    add_detection(f, {0, 0, 3.0 - 0.4 * double(i)}, kChairSize * 1.02, "toilet", 0.99, 2.9 - 0.4 * double(i));
    const FrameAssociations log = map.integrate(f, i);
    ASSERT_EQ(log.associations[0].action, AssociationAction::kept) << "frame " << i;
  }
  ASSERT_EQ(map.objects().size(), 1u);
  const ObjectRecord& r = map.objects()[0];
  EXPECT_EQ(r.label, "chair");
  EXPECT_EQ(r.s_obj, before.s_obj);
  EXPECT_EQ(r.world.center, before.world.center);
  EXPECT_EQ(r.world.extent, before.world.extent);
  EXPECT_EQ(r.last_update_frame, 0u);
  EXPECT_EQ(r.last_seen_frame, 5u);
  EXPECT_EQ(r.frames_seen, 6u);
  EXPECT_EQ(r.latest_label, "toilet");  // the baseline follows the detector
}

TEST(ObjectMap, EqualScoreDoesNotOverwrite) {
  ObjectMap map{OisConfig{}};
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity());
  add_detection(f0, {0, 0, 3.0}, kChairSize, "chair", 0.5, 3.5);
  add_detection(f0, {0, 0, 3.0}, kChairSize, "couch", 0.5, 3.5);
  const FrameAssociations log = map.integrate(f0, 0);
  ASSERT_EQ(map.objects().size(), 1u);
  EXPECT_EQ(log.associations[1].action, AssociationAction::kept);
  EXPECT_EQ(map.objects()[0].label, "chair");
  EXPECT_EQ(map.objects()[0].frames_seen, 1u);  // two detections in one frame count once
}

TEST(ObjectMap, OverlapBelowTheThresholdCreatesANewObject) {
  ObjectMap map{OisConfig{}};
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity());
  add_detection(f0, {0, 0, 3.0}, kChairSize, "chair", 0.9, 2.9);
  // Shifted sideways by a third of its width: IoU = (2/3) / (4/3) = 0.5 at equal depth.
  add_detection(f0, {0.5 / 3.0, 0, 3.0}, kChairSize, "chair", 0.9, 2.9);
  const FrameAssociations log = map.integrate(f0, 0);
  ASSERT_EQ(map.objects().size(), 2u);
  EXPECT_EQ(log.associations[1].action, AssociationAction::created);
  EXPECT_EQ(log.associations[1].candidates, 1u);
  EXPECT_EQ(log.associations[1].projected, 1u);
}

TEST(ObjectMap, IouThresholdIsConfigurable) {
  OisConfig loose;
  loose.iou_threshold = 0.4;
  ObjectMap map{loose};
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity());
  add_detection(f0, {0, 0, 3.0}, kChairSize, "chair", 0.9, 2.9);
  add_detection(f0, {0.5 / 3.0, 0, 3.0}, kChairSize, "chair", 0.9, 2.9);
  map.integrate(f0, 0);
  EXPECT_EQ(map.objects().size(), 1u);
}

TEST(ObjectMap, CandidateBehindTheCameraIsSkipped) {
  ObjectMap map{OisConfig{}};
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity());
  add_detection(f0, {0, 0, 5.0}, kChairSize, "chair", 0.9, 4.9);
  map.integrate(f0, 0);
  // The camera drives 10 m past the chair: it is now 5 m behind, where a naive projection would mirror it
  // exactly onto the new detection 5 m ahead.
  OisFrame f1 = make_frame(translation_pose({0, 0, 10}), 1.0);
  add_detection(f1, {0, 0, 5.0}, kChairSize, "chair", 0.9, 4.9);
  const FrameAssociations log = map.integrate(f1, 1);
  EXPECT_EQ(map.objects().size(), 2u);
  EXPECT_EQ(log.associations[0].action, AssociationAction::created);
  EXPECT_EQ(log.associations[0].candidates, 1u);
  EXPECT_EQ(log.associations[0].projected, 0u);
}

TEST(ObjectMap, CandidateOutsideTheImageIsSkipped) {
  ObjectMap map{OisConfig{}};
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity());
  add_detection(f0, {0, 0, 5.0}, kChairSize, "chair", 0.9, 4.9);
  map.integrate(f0, 0);
  OisFrame f1 = make_frame(translation_pose({4, 0, 0}), 1.0);  // the first chair is now far to the left
  add_detection(f1, {0, 0, 5.0}, kChairSize, "chair", 0.9, 4.9);
  const FrameAssociations log = map.integrate(f1, 1);
  EXPECT_EQ(map.objects().size(), 2u);
  EXPECT_EQ(log.associations[0].candidates, 1u);
  EXPECT_EQ(log.associations[0].projected, 0u);
}

TEST(ObjectMap, MatchesTheCandidateWithTheHighestIou) {
  OisConfig config;
  ObjectMap map{config};
  // Seen from the side (camera looking along -x) two boxes 0.6 m apart in depth do not overlap enough.
  Eigen::Isometry3d side = Eigen::Isometry3d::Identity();
  side.linear().col(0) = Eigen::Vector3d(0, 0, 1);
  side.linear().col(1) = Eigen::Vector3d(0, 1, 0);
  side.linear().col(2) = Eigen::Vector3d(-1, 0, 0);
  ASSERT_NEAR(side.linear().determinant(), 1.0, 1e-12);
  side.translation() = Eigen::Vector3d(10, 0, 5.3);
  OisFrame f0 = make_frame(side);
  const Eigen::Vector3d size(1, 1, 1);
  const Eigen::Vector3d a(0, 0, 5.0), b(0, 0, 5.6);
  add_detection(f0, side.inverse() * a, size, "a", 0.9, 3);
  add_detection(f0, side.inverse() * b, size, "b", 0.9, 3);
  map.integrate(f0, 0);
  ASSERT_EQ(map.objects().size(), 2u);
  // From the front both project onto a detection at z = 5.5, the farther one more closely.
  OisFrame f1 = make_frame(Eigen::Isometry3d::Identity(), 1.0);
  add_detection(f1, {0, 0, 5.5}, size, "c", 0.1, 1.0);
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  const double iou_a = iou(project_world_box({a, size}, identity, f1.camera, 0.05).box, f1.detections[0].box);
  const double iou_b = iou(project_world_box({b, size}, identity, f1.camera, 0.05).box, f1.detections[0].box);
  ASSERT_GT(iou_a, config.iou_threshold);
  ASSERT_GT(iou_b, iou_a);
  const FrameAssociations log = map.integrate(f1, 1);
  EXPECT_EQ(log.associations[0].action, AssociationAction::kept);
  EXPECT_EQ(log.associations[0].object, map.objects()[1].id);
  EXPECT_DOUBLE_EQ(log.associations[0].iou, iou_b);
}

TEST(ObjectMap, OnlyTheKNearestObjectsAreCandidates) {
  OisConfig config;
  config.k_nearest = 2;
  ObjectMap map{config};
  OisFrame f0 = make_frame(Eigen::Isometry3d::Identity());
  for (int i = 0; i < 5; ++i) add_detection(f0, {-1.2 + 0.6 * i, 0, 6.0}, {0.3, 0.3, 0.3}, "box", 0.5, 5.0);
  map.integrate(f0, 0);
  ASSERT_EQ(map.objects().size(), 5u);
  OisFrame f1 = make_frame(Eigen::Isometry3d::Identity(), 1.0);
  add_detection(f1, {1.2, 0, 6.0}, {0.3, 0.3, 0.3}, "box", 0.5, 5.0);
  const FrameAssociations log = map.integrate(f1, 1);
  EXPECT_EQ(log.associations[0].candidates, 2u);
  EXPECT_EQ(log.associations[0].object, 4u);
  EXPECT_EQ(log.associations[0].action, AssociationAction::kept);
}

}  // namespace
}  // namespace scoretrack::persist
