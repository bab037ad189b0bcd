#include <gtest/gtest.h>

#include "persist_test_support.hpp"
#include "scoretrack/persist/camera.hpp"
#include "scoretrack/persist/image_box.hpp"

namespace scoretrack::persist {
namespace {

using testing::test_camera;

TEST(Projection, KnownBoxProjectsToItsCornersBoundingBox) {
  // Corners at x, y = +-1 and z = 4..6: the widest extent is at z = 4, 500 * 1 / 4 = 125 px.
  const Projection p =
      project_world_box({{0, 0, 5}, {2, 2, 2}}, Eigen::Isometry3d::Identity(), test_camera(), 0.05);
  ASSERT_EQ(p.status, ProjectionStatus::visible);
  EXPECT_NEAR(p.box.x1, 195.0, 1e-9);
  EXPECT_NEAR(p.box.x2, 445.0, 1e-9);
  EXPECT_NEAR(p.box.y1, 115.0, 1e-9);
  EXPECT_NEAR(p.box.y2, 365.0, 1e-9);
}

TEST(Projection, UsesTheWorldToCameraTransform) {
  // Camera at world (1, 0, 0): a box at world (1, 0, 5) is straight ahead.
  const Eigen::Isometry3d world_from_camera = testing::translation_pose({1, 0, 0});
  const Projection p =
      project_world_box({{1, 0, 5}, {2, 2, 2}}, world_from_camera.inverse(), test_camera(), 0.05);
  ASSERT_EQ(p.status, ProjectionStatus::visible);
  EXPECT_NEAR(p.box.x1, 195.0, 1e-9);
  EXPECT_NEAR(p.box.x2, 445.0, 1e-9);
}

TEST(Projection, BoxPartlyOutsideTheImageIsClipped) {
  const Projection p =
      project_world_box({{3, 0, 5}, {2, 2, 2}}, Eigen::Isometry3d::Identity(), test_camera(), 0.05);
  ASSERT_EQ(p.status, ProjectionStatus::visible);
  EXPECT_NEAR(p.box.x1, 320.0 + 500.0 * 2.0 / 6.0, 1e-9);  // nearest-left edge is the farthest corner
  EXPECT_EQ(p.box.x2, 640.0);
}

TEST(Projection, BoxTheCameraIsInsideCoversTheImage) {
  // Part of the box is behind the camera: its edges are cut at the near plane, not mirrored.
  const Projection p =
      project_world_box({{0, 0, 0.5}, {1, 1, 2}}, Eigen::Isometry3d::Identity(), test_camera(), 0.05);
  ASSERT_EQ(p.status, ProjectionStatus::visible);
  EXPECT_EQ(p.box.x1, 0.0);
  EXPECT_EQ(p.box.y1, 0.0);
  EXPECT_EQ(p.box.x2, 640.0);
  EXPECT_EQ(p.box.y2, 480.0);
}

TEST(Projection, BoxBehindTheCameraIsReportedAsSuch) {
  const Projection p =
      project_world_box({{0, 0, -5}, {2, 2, 2}}, Eigen::Isometry3d::Identity(), test_camera(), 0.05);
  EXPECT_EQ(p.status, ProjectionStatus::behind_camera);
}

TEST(Projection, BoxBesideTheImageIsReportedOutside) {
  const Projection p =
      project_world_box({{20, 0, 5}, {1, 1, 1}}, Eigen::Isometry3d::Identity(), test_camera(), 0.05);
  EXPECT_EQ(p.status, ProjectionStatus::outside_image);
}

TEST(ImageBoxIou, MatchesHandComputedOverlaps) {
  const ImageBox a{0, 0, 10, 10};
  EXPECT_DOUBLE_EQ(iou(a, a), 1.0);
  EXPECT_DOUBLE_EQ(iou(a, {5, 0, 15, 10}), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(iou(a, {0, 0, 5, 5}), 25.0 / 100.0);
  EXPECT_DOUBLE_EQ(iou(a, {10, 0, 20, 10}), 0.0);  // touching edges
  EXPECT_DOUBLE_EQ(iou(a, {20, 20, 30, 30}), 0.0);
  EXPECT_DOUBLE_EQ(iou(a, {5, 5, 5, 5}), 0.0);  // degenerate
  EXPECT_DOUBLE_EQ(iou({5, 0, 15, 10}, a), iou(a, {5, 0, 15, 10}));
}

TEST(ImageBoxClip, KeepsThePartInsideTheImage) {
  const auto c = clip_to_image({-10, 20, 700, 500}, 640, 480);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->x1, 0.0);
  EXPECT_EQ(c->y1, 20.0);
  EXPECT_EQ(c->x2, 640.0);
  EXPECT_EQ(c->y2, 480.0);
  EXPECT_FALSE(clip_to_image({650, 0, 700, 10}, 640, 480));
}

}  // namespace
}  // namespace scoretrack::persist
