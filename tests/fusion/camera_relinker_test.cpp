// centerTrack_id_rearrangement.py on hand-made frames.
#include <gtest/gtest.h>

#include "fusion_test_support.hpp"
#include "scoretrack/fusion/camera_relinker.hpp"

namespace scoretrack::fusion {
namespace {

using testing::camera;

std::vector<std::int64_t> ids(const std::vector<SecondTracklet>& f) {
  std::vector<std::int64_t> out;
  for (const auto& t : f) out.push_back(t.id);
  return out;
}

TEST(CameraRelinker, NumbersTheFirstFrameAndLinksOnPlainDistanceWithCenterPointGates) {
  CameraRelinker r(tracking::cbmot_fusion_preset());
  r.reset_scene();
  // Lines 155-162: the scene's first frame numbers its boxes 1, 2, 3 in file order (file ids ignored).
  std::vector<SecondTracklet> f1{camera(0, 0, 0.5, 77), camera(10, 0, 0.5, 77),
                                 camera(20, 0, 0.5, 5, ObjectClass::pedestrian)};
  r.relink(f1);
  EXPECT_EQ(ids(f1), (std::vector<std::int64_t>{1, 2, 3}));
  // Lines 55-71: car gate 4 m (CenterPoint's table, not CBMOT's 3 m), inclusive, no motion step; the
  // pedestrian moved 1.2 m > 1 m and gets the next id (lines 200-202).
  std::vector<SecondTracklet> f2{camera(14, 0, 0.5, 1), camera(4.0, 0, 0.5, 1),
                                 camera(21.2, 0, 0.5, 1, ObjectClass::pedestrian)};
  r.relink(f2);
  EXPECT_EQ(ids(f2), (std::vector<std::int64_t>{2, 1, 4}));
}

TEST(CameraRelinker, GreedyRowsAreTheCurrentFrameInFileOrder) {
  CameraRelinker r(tracking::cbmot_fusion_preset());
  r.reset_scene();
  std::vector<SecondTracklet> f1{camera(0, 0, 0.5, 0), camera(3, 0, 0.5, 0)};
  r.relink(f1);
  // Row 0 (x 2.9) takes the nearest previous box (x 3, id 2); row 1 (x 1.4) then takes x 0 (id 1).
  std::vector<SecondTracklet> f2{camera(2.9, 0, 0.5, 0), camera(1.4, 0, 0.5, 0)};
  r.relink(f2);
  EXPECT_EQ(ids(f2), (std::vector<std::int64_t>{2, 1}));
}

TEST(CameraRelinker, AnEmptyFrameBreaksEveryLinkAndScenesRestartAtOne) {
  CameraRelinker r(tracking::cbmot_fusion_preset());
  r.reset_scene();
  std::vector<SecondTracklet> f1{camera(0, 0, 0.5, 0)};
  r.relink(f1);
  std::vector<SecondTracklet> empty;
  r.relink(empty);  // previous_token is now the empty frame (line 204)
  std::vector<SecondTracklet> f3{camera(0, 0, 0.5, 0)};
  r.relink(f3);
  EXPECT_EQ(ids(f3), (std::vector<std::int64_t>{2}));
  r.reset_scene();  // line 157
  std::vector<SecondTracklet> g{camera(0, 0, 0.5, 0)};
  r.relink(g);
  EXPECT_EQ(ids(g), (std::vector<std::int64_t>{1}));
}

TEST(CameraRelinker, HungarianRelinkingIsAnOptimalAssignment) {
  tracking::FusionConfig c = tracking::cbmot_fusion_preset();
  c.relink_matching = tracking::PairMatching::hungarian;
  CameraRelinker r(c);
  r.reset_scene();
  std::vector<SecondTracklet> f1{camera(0, 0, 0.5, 0), camera(3, 0, 0.5, 0)};
  r.relink(f1);
  // Greedy gives row 0 (x 1.6) id 2 (1.4 m) and leaves row 1 (x 6.5, 3.5 m from id 2 only) a new id 3;
  // the optimal assignment links both: row 0 -> id 1 (1.6 m), row 1 -> id 2.
  std::vector<SecondTracklet> f2{camera(1.6, 0, 0.5, 0), camera(6.5, 0, 0.5, 0)};
  r.relink(f2);
  EXPECT_EQ(ids(f2), (std::vector<std::int64_t>{1, 2}));
  CameraRelinker g(tracking::cbmot_fusion_preset());
  g.reset_scene();
  std::vector<SecondTracklet> g1{camera(0, 0, 0.5, 0), camera(3, 0, 0.5, 0)};
  g.relink(g1);
  std::vector<SecondTracklet> g2{camera(1.6, 0, 0.5, 0), camera(6.5, 0, 0.5, 0)};
  g.relink(g2);
  EXPECT_EQ(ids(g2), (std::vector<std::int64_t>{2, 3}));
}

}  // namespace
}  // namespace scoretrack::fusion
