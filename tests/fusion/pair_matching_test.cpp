#include <gtest/gtest.h>

#include <cmath>

#include "fusion_test_support.hpp"
#include "scoretrack/fusion/pair_matching.hpp"

namespace scoretrack::fusion {
namespace {

using testing::camera;
using testing::lidar;

tracking::FusionConfig flat_gates() {
  tracking::FusionConfig c;
  c.v_min = c.v_max = 1.0;  // gate factor 1
  return c;
}

TEST(VelocityGateFactor, FollowsFusionPyLines87To92) {
  tracking::FusionConfig c;  // v_min 0.4, v_max 1.9, v_weight 0.8
  // fusion.py 88-89: a median of 0 gives 1 for a standing tracklet and v_max for a moving one.
  EXPECT_EQ(velocity_gate_factor(0.0, 0.0, c), 1.0);
  EXPECT_EQ(velocity_gate_factor(0.5, 0.0, c), 1.9);
  // fusion.py 91: clip((v / median) ** weight, v_min, v_max).
  EXPECT_DOUBLE_EQ(velocity_gate_factor(2.0, 1.0, c), std::pow(2.0, 0.8));
  EXPECT_EQ(velocity_gate_factor(100.0, 1.0, c), 1.9);
  EXPECT_EQ(velocity_gate_factor(0.0, 1.0, c), 0.4);  // 0 ** 0.8 = 0, clipped up
}

TEST(PairMatcher, GreedyServesFirstTrackletsInListOrderNotByGlobalMinimum) {
  // fusion.py 54-58: row 0 takes its nearest column (1.1 m) although row 1 is 0.1 m from it.
  const std::vector<FirstTracklet> first{lidar(0, 0, 0.5, 1), lidar(1.0, 0, 0.5, 2)};
  const std::vector<SecondTracklet> second{camera(1.1, 0, 0.5, 1), camera(-2.0, 0, 0.5, 2)};
  PairMatcher m(flat_gates());
  EXPECT_EQ(m.match({first, second, nullptr}), (std::vector<int>{0, 1}));  // 1.1 + 3.0 m
  tracking::FusionConfig h = flat_gates();
  h.matching = tracking::PairMatching::hungarian;
  PairMatcher opt(h);
  EXPECT_EQ(opt.match({first, second, nullptr}), (std::vector<int>{1, 0}));  // 2.0 + 0.1 m
}

TEST(PairMatcher, GreedyTakesTheLowestIndexOnTiesAndSkipsTakenColumns) {
  const std::vector<FirstTracklet> first{lidar(0, 0, 0.5, 1), lidar(0, 0, 0.5, 2), lidar(0, 0, 0.5, 3)};
  const std::vector<SecondTracklet> second{camera(0, 1, 0.5, 1), camera(0, -1, 0.5, 2)};
  PairMatcher m(flat_gates());
  EXPECT_EQ(m.match({first, second, nullptr}), (std::vector<int>{0, 1, -1}));
}

TEST(PairMatcher, ClassGateIsInclusiveAndClassesMustAgree) {
  // fusion.py 81 and 95: same class, dist <= gate * factor (car 3 m).
  const std::vector<FirstTracklet> first{lidar(0, 0, 0.5, 1), lidar(100, 0, 0.5, 2), lidar(200, 0, 0.5, 3)};
  const std::vector<SecondTracklet> second{camera(3.0, 0, 0.5, 1), camera(103.0001, 0, 0.5, 2),
                                           camera(200, 0, 0.5, 3, ObjectClass::truck)};
  PairMatcher m(flat_gates());
  EXPECT_EQ(m.match({first, second, nullptr}), (std::vector<int>{0, -1, -1}));
}

TEST(PairMatcher, GateScalesWithSpeedAgainstTheSceneMedianOfClassAndAttribute) {
  SpeedMedians medians;
  medians.add(ObjectClass::car, BoxAttribute::vehicle_moving, 5.0);
  medians.finish();
  tracking::FusionConfig c;  // 0.4 .. 1.9, weight 0.8
  // Speed 10 against median 5: factor 2^0.8 = 1.741 -> car gate 5.223 m.
  const std::vector<FirstTracklet> fast{
      lidar(0, 0, 0.5, 1, ObjectClass::car, {10, 0}, BoxAttribute::vehicle_moving)};
  const std::vector<SecondTracklet> at5{camera(5.2, 0, 0.5, 1)};
  const std::vector<SecondTracklet> at53{camera(5.3, 0, 0.5, 1)};
  PairMatcher m(c);
  EXPECT_EQ(m.match({fast, at5, &medians})[0], 0);
  EXPECT_EQ(m.match({fast, at53, &medians})[0], -1);
  // Speed 1: factor clip(0.2^0.8 = 0.276) = 0.4 -> 1.2 m.
  const std::vector<FirstTracklet> slow{
      lidar(0, 0, 0.5, 1, ObjectClass::car, {1, 0}, BoxAttribute::vehicle_moving)};
  const std::vector<SecondTracklet> at13{camera(1.3, 0, 0.5, 1)};
  EXPECT_EQ(m.match({slow, at13, &medians})[0], -1);
}

TEST(PairMatcher, HungarianMaximisesMatchesWhereGreedyDoesNot) {
  // Row 0 greedily takes col 0, leaving row 1 (which only reaches col 0) unmatched.
  const std::vector<FirstTracklet> first{lidar(0, 0, 0.5, 1), lidar(-2.5, 0, 0.5, 2)};
  const std::vector<SecondTracklet> second{camera(0.1, 0, 0.5, 1), camera(2.0, 0, 0.5, 2)};
  PairMatcher g(flat_gates());
  EXPECT_EQ(g.match({first, second, nullptr}), (std::vector<int>{0, -1}));
  tracking::FusionConfig h = flat_gates();
  h.matching = tracking::PairMatching::hungarian;
  PairMatcher opt(h);
  EXPECT_EQ(opt.match({first, second, nullptr}), (std::vector<int>{1, 0}));
}

TEST(SpeedMedians, AreNumpyMediansPerClassAndAttribute) {
  SpeedMedians m;
  for (double v : {3.0, 1.0, 2.0}) m.add(ObjectClass::car, BoxAttribute::vehicle_moving, v);
  for (double v : {4.0, 1.0, 2.0, 3.0}) m.add(ObjectClass::car, BoxAttribute::vehicle_parked, v);
  m.finish();
  EXPECT_EQ(*m.median(ObjectClass::car, BoxAttribute::vehicle_moving), 2.0);
  EXPECT_EQ(*m.median(ObjectClass::car, BoxAttribute::vehicle_parked), 2.5);
  EXPECT_FALSE(m.median(ObjectClass::bus, BoxAttribute::vehicle_moving));
}

}  // namespace
}  // namespace scoretrack::fusion
