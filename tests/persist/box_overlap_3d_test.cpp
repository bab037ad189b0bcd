#include "scoretrack/persist/box_overlap_3d.hpp"

#include <gtest/gtest.h>

#include "scoretrack/sim/random.hpp"

namespace scoretrack::persist {
namespace {

TEST(BoxOverlap3d, IouOfKnownBoxes) {
  const WorldBox a{{0, 0, 0}, {2, 2, 2}};
  EXPECT_DOUBLE_EQ(iou_3d(a, a), 1.0);
  // Shifted by half an edge along x: intersection 4, union 12.
  EXPECT_DOUBLE_EQ(iou_3d(a, {{1, 0, 0}, {2, 2, 2}}), 4.0 / 12.0);
  // A box inside another: the volume ratio.
  EXPECT_DOUBLE_EQ(iou_3d(a, {{0, 0, 0}, {1, 1, 1}}), 1.0 / 8.0);
  // Touching faces and apart: no overlap.
  EXPECT_EQ(iou_3d(a, {{2, 0, 0}, {2, 2, 2}}), 0.0);
  EXPECT_EQ(iou_3d(a, {{0, 0, 5}, {2, 2, 2}}), 0.0);
}

TEST(BoxOverlap3d, IouIsSymmetricAndInTheUnitInterval) {
  sim::Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const WorldBox a{{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)},
                     {rng.uniform(0.1, 2), rng.uniform(0.1, 2), rng.uniform(0.1, 2)}};
    const WorldBox b{{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)},
                     {rng.uniform(0.1, 2), rng.uniform(0.1, 2), rng.uniform(0.1, 2)}};
    const double v = iou_3d(a, b);
    EXPECT_EQ(v, iou_3d(b, a));
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
    // Overlap needs the centres within the sum of the half diagonals (the merge search relies on it).
    if (v > 0.0) {
      EXPECT_LT((a.center - b.center).norm(), half_diagonal(a) + half_diagonal(b));
    }
  }
}

TEST(BoxOverlap3d, RelativeCentreDistanceScalesByTheMeanExtent) {
  const WorldBox a{{0, 0, 0}, {0.5, 0.5, 0.9}};
  EXPECT_EQ(relative_centre_distance(a, a), 0.0);
  EXPECT_DOUBLE_EQ(relative_centre_distance(a, {{0.5, 0, 0}, {0.5, 0.5, 0.9}}), 1.0);  // face to face
  EXPECT_DOUBLE_EQ(relative_centre_distance(a, {{0, 0.3, 0.4}, {0.5, 0.7, 0.7}}), std::sqrt(0.25 + 0.25));
  EXPECT_DOUBLE_EQ(half_diagonal({{0, 0, 0}, {2, 3, 6}}), 3.5);
}

}  // namespace
}  // namespace scoretrack::persist
