// The Kalman tracker: its config keys, the score lifecycle it shares with the point tracker, and whole
// frames through it.
#include "scoretrack/tracking/kalman/kalman_tracker.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/tracking/kalman/preprocess.hpp"

namespace scoretrack::tracking::kalman {
namespace {

TrackerConfig kalman_config() {
  TrackerConfig c = *preset("cbmot-score");
  c.tracker = TrackerKind::kalman;
  return c;
}

std::string error_of(const nlohmann::json& j) {
  try {
    apply_config_json(TrackerConfig{}, j, "cfg.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(KalmanConfig, EveryKeyIsCheckedAndNamedInTheError) {
  EXPECT_EQ(error_of({{"kalman", {{"foo", 1}}}}), "cfg.json: \"kalman.foo\": unknown parameter");
  EXPECT_EQ(error_of({{"kalman", {{"gate", {{"car", -1}}}}}}),
            "cfg.json: \"kalman.gate.car\": must be in [0, inf)");
  EXPECT_EQ(error_of({{"kalman", {{"gate", {{"lorry", 1}}}}}}),
            "cfg.json: \"kalman.gate\": unknown class \"lorry\"");
  EXPECT_EQ(error_of({{"kalman", {{"two_stage", 1}}}}),
            "cfg.json: \"kalman.two_stage\": expected true or false");
  EXPECT_EQ(error_of({{"kalman", {{"high_score", "x"}}}}),
            "cfg.json: \"kalman.high_score\": expected a number");
  EXPECT_EQ(error_of({{"kalman", {{"nms_iou", 0}}}}), "cfg.json: \"kalman.nms_iou\": must be in (0, 1]");
  EXPECT_NE(error_of({{"kalman", {{"motion", {{"car", "spline"}}}}}})
                .find("\"kalman.motion.car\": expected one of cv, ctrv"),
            std::string::npos);
  EXPECT_NE(error_of({{"kalman", {{"cost", "l1"}}}}).find("expected one of centre, mahalanobis, iou, giou"),
            std::string::npos);
  EXPECT_NE(error_of({{"kalman", {{"solver", "auction"}}}}).find("\"kalman.solver\""), std::string::npos);
  EXPECT_EQ(error_of({{"tracker", "sort"}}), "cfg.json: \"tracker\": expected \"point\" or \"kalman\"");
  EXPECT_EQ(error_of({{"kalman", 3}}), "cfg.json: \"kalman\": expected an object {parameter: value}");
}

TEST(KalmanConfig, SetParameterReachesEveryKeyForOneOrAllClasses) {
  TrackerConfig c = kalman_config();
  set_parameter(c, "kalman.gate.car", "1.5");
  set_parameter(c, "kalman.motion", "cv");
  set_parameter(c, "kalman.cost.pedestrian", "giou");
  set_parameter(c, "kalman.two_stage", "false");
  set_parameter(c, "kalman.r_vel", "0.7");
  EXPECT_DOUBLE_EQ(c.kalman.classes[class_index(ObjectClass::car)].gate, 1.5);
  EXPECT_DOUBLE_EQ(c.kalman.classes[class_index(ObjectClass::bus)].gate, 5.5);
  EXPECT_EQ(c.kalman.classes[class_index(ObjectClass::truck)].motion, "cv");
  EXPECT_EQ(c.kalman.classes[class_index(ObjectClass::pedestrian)].cost, "giou");
  EXPECT_EQ(c.kalman.classes[class_index(ObjectClass::car)].cost, "centre");
  EXPECT_FALSE(c.kalman.two_stage);
  EXPECT_DOUBLE_EQ(c.kalman.classes[class_index(ObjectClass::barrier)].noise.velocity, 0.7);
  EXPECT_THROW(set_parameter(c, "kalman.gate.car", "-2"), ConfigError);
  EXPECT_THROW(set_parameter(c, "kalman.nope", "1"), ConfigError);
}

TEST(KalmanConfig, DumpedConfigReadsBackToTheSameConfig) {
  TrackerConfig c = kalman_config();
  set_parameter(c, "kalman.gate.car", "0.8");
  set_parameter(c, "kalman.cost.car", "iou");
  set_parameter(c, "kalman.solver", "greedy");
  const auto dumped = to_json(c);
  EXPECT_EQ(dumped["tracker"], "kalman");
  EXPECT_EQ(dumped["kalman"]["cost"]["car"], "iou");
  EXPECT_EQ(to_json(apply_config_json(TrackerConfig{}, dumped, "dump")), dumped);
  // The point tracker's configs print as before: no Kalman keys.
  EXPECT_FALSE(to_json(*preset("cbmot-score")).contains("kalman"));
  EXPECT_FALSE(to_json(*preset("cbmot-score")).contains("tracker"));
}

TEST(ScoreLifecycle, ReproducesTheCbmotWorkedExample) {
  // tracker.md 3.7, multiplication: 0.6 W, 0.7 W, 0.5 c, 0.51 W, 0.31 c, 0.11 c, deleted.
  const TrackerConfig c = *preset("cbmot-score");
  LifeState s = born(c, 0.6, true);
  EXPECT_TRUE(written(c, s));
  s = matched(c, s, 0.5);
  EXPECT_NEAR(s.score, 0.7, 1e-12);
  EXPECT_TRUE(written(c, s));
  s = *missed(c, s);
  EXPECT_NEAR(s.score, 0.5, 1e-12);
  EXPECT_FALSE(written(c, s));
  s = matched(c, s, 0.3);
  EXPECT_NEAR(s.score, 0.51, 1e-12);
  s = *missed(c, s);
  s = *missed(c, s);
  EXPECT_NEAR(s.score, 0.11, 1e-12);
  EXPECT_EQ(s.age, 3);
  EXPECT_FALSE(missed(c, s).has_value());
  // With an activation threshold a coasting tracklet stays written while its score is above it.
  TrackerConfig a = c;
  a.activation_threshold = 0.2;
  LifeState t = born(a, 0.9, true);
  t = *missed(a, t);
  EXPECT_TRUE(written(a, t));  // 0.7 > 0.2
  t = *missed(a, t);
  t = *missed(a, t);
  t = *missed(a, t);
  EXPECT_NEAR(t.score, 0.1, 1e-12);
  EXPECT_FALSE(written(a, t));
  // Later births are written only above the detection threshold.
  EXPECT_FALSE(written(c, born(c, 0.0, false)));
  EXPECT_TRUE(written(c, born(c, 0.01, false)));
}

Box car_at(double x, double y, double vx, double score) {
  Box b;
  b.translation = {x, y, 1};
  b.size = {2, 4.5, 1.6};
  b.rotation = quat_of_yaw(0);
  b.velocity = {vx, 0};
  b.name = ObjectClass::car;
  b.score = score;
  return b;
}

Box barrier_far_away() {
  Box b = car_at(500, 500, 0, 0.5);
  b.name = ObjectClass::barrier;
  return b;
}

TEST(KalmanTracker, KeepsTheIdThroughMissesAndWritesCoastingTrackletsAtTheirPrediction) {
  TrackerConfig c = kalman_config();
  c.activation_threshold = 0.3;
  KalmanTracker t(c);
  std::uint64_t id = 0;
  for (int f = 0; f < 4; ++f) {
    const std::vector<Box> dets{car_at(10.0 * 0.5 * f, 0, 10, 0.8), barrier_far_away()};
    const auto& out = t.step(dets, f == 0 ? 0.0 : 0.5);
    ASSERT_EQ(out.size(), 1u) << f;  // barriers are tracked, not written
    if (f == 0) id = out[0].id;
    EXPECT_EQ(out[0].id, id);
  }
  // Two missed frames: written at the predicted centre (about 20 and 25 m) while the score is above 0.3.
  for (int f = 4; f < 6; ++f) {
    const std::vector<Box> dets{barrier_far_away()};
    const auto& out = t.step(dets, 0.5);
    ASSERT_EQ(out.size(), 1u) << f;
    EXPECT_EQ(out[0].id, id);
    EXPECT_NEAR(out[0].box.translation[0], 5.0 * f, 0.3) << f;
    EXPECT_LT(out[0].box.score, 1.0);
  }
  const std::vector<Box> dets{car_at(30.1, 0.1, 10, 0.8), barrier_far_away()};
  const auto& out = t.step(dets, 0.5);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, id);
  // The filtered centre lies between the prediction and the detection.
  EXPECT_GT(out[0].box.translation[1], 0.0);
  EXPECT_LT(out[0].box.translation[1], 0.1);
}

TEST(KalmanTracker, LowScoreDetectionsOnlyContinueTracklets) {
  TrackerConfig c = kalman_config();
  c.kalman.classes[class_index(ObjectClass::car)].high_score = 0.5;
  KalmanTracker t(c);
  // Frame 0: one confident car and one weak one; only the confident one starts a tracklet.
  t.step(std::vector<Box>{car_at(0, 0, 0, 0.9), car_at(20, 0, 0, 0.2)}, 0.0);
  EXPECT_EQ(t.tracklets().size(), 1u);
  KalmanTracker u(c);
  u.step(std::vector<Box>{car_at(0, 0, 0, 0.9), barrier_far_away()}, 0.0);
  const auto& out =
      u.step(std::vector<Box>{car_at(0.2, 0, 0, 0.2), car_at(20, 0, 0, 0.2), barrier_far_away()}, 0.5);
  ASSERT_EQ(out.size(), 1u);  // the weak detection continued the car; the other weak one was not born
  EXPECT_EQ(out[0].id, 1u);
  c.kalman.low_births = true;
  KalmanTracker v(c);
  v.step(std::vector<Box>{car_at(0, 0, 0, 0.9), barrier_far_away()}, 0.0);
  EXPECT_EQ(
      v.step(std::vector<Box>{car_at(0.2, 0, 0, 0.2), car_at(20, 0, 0, 0.2), barrier_far_away()}, 0.5).size(),
      2u);
}

TEST(Preprocess, ScoreFloorAndNmsPerClass) {
  KalmanConfig k;
  k.classes[class_index(ObjectClass::car)].score_floor = 0.1;
  k.classes[class_index(ObjectClass::car)].nms_iou = 0.5;
  Box ped = car_at(0.1, 0, 0, 0.3);
  ped.name = ObjectClass::pedestrian;
  const std::vector<Box> dets{car_at(0, 0, 0, 0.6), car_at(0.2, 0, 0, 0.7), car_at(3, 0, 0, 0.65),
                              car_at(40, 0, 0, 0.05), ped};
  const auto kept = preprocess(dets, k, ClassSet::all());
  // The 0.6 car overlaps the 0.7 one (IoU 0.91) and goes; the 3 m one (IoU 0.2) stays; the 0.05 one is
  // under the floor; the pedestrian is another class.
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_DOUBLE_EQ(kept[0].score, 0.7);
  EXPECT_DOUBLE_EQ(kept[1].score, 0.65);
  EXPECT_EQ(kept[2].name, ObjectClass::pedestrian);
}

}  // namespace
}  // namespace scoretrack::tracking::kalman
