#include "scoretrack/tune/detector_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace scoretrack::tune {
namespace {

// One scene of `n` samples 0.5 s apart: a car at (10 + 4 t, 5) and a pedestrian standing at (0, 20).
eval::GroundTruth two_objects(std::size_t n) {
  eval::GroundTruth gt;
  gt.split = "test";
  eval::GtScene scene{"scene-token", "scene-0001", {}};
  for (std::size_t k = 0; k < n; ++k) {
    eval::GtSample s;
    s.token = "s" + std::to_string(k);
    s.timestamp = static_cast<std::int64_t>(k) * 500000;
    eval::GtBox car;
    car.translation = {10.0 + 4.0 * 0.5 * k, 5.0, 1.0};
    car.name = ObjectClass::car;
    car.instance_token = "car";
    eval::GtBox ped;
    ped.translation = {0.0, 20.0, 1.0};
    ped.name = ObjectClass::pedestrian;
    ped.instance_token = "ped";
    s.boxes = {car, ped};
    scene.samples.push_back(s);
  }
  gt.scenes.push_back(scene);
  gt.build_index();
  return gt;
}

std::vector<io::Frame> frames_of(const eval::GroundTruth& gt) {
  std::vector<io::Frame> out;
  for (const auto& s : gt.scenes.front().samples)
    out.push_back({s.token, 1e-6 * static_cast<double>(s.timestamp), out.empty()});
  return out;
}

TEST(GtVelocities, AreTheCentreDifferencesOfTheNeighbouringAnnotations) {
  const auto gt = two_objects(5);
  const auto v = gt_velocities(gt.scenes.front());
  for (std::size_t k = 0; k < 5; ++k) {
    ASSERT_TRUE(v[k][0].has_value());
    EXPECT_NEAR((*v[k][0])[0], 4.0, 1e-9);
    EXPECT_NEAR((*v[k][0])[1], 0.0, 1e-9);
    EXPECT_NEAR((*v[k][1])[0], 0.0, 1e-9);
  }
}

TEST(MeasureDetector, RecoversAKnownCentreAndVelocityNoise) {
  const std::size_t n = 4000;
  const auto gt = two_objects(n);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> pos(0.0, 0.3), vel(0.0, 0.8);
  std::vector<std::vector<Box>> boxes(n);
  for (std::size_t k = 0; k < n; ++k) {
    Box car;
    car.name = ObjectClass::car;
    car.translation = {10.0 + 2.0 * k + pos(rng), 5.0 + pos(rng), 1.0};
    car.velocity = {4.0 + vel(rng), vel(rng)};
    car.score = 0.9;
    Box duplicate = car;  // a lower-scoring second box on the same car
    duplicate.translation[0] += 0.5;
    duplicate.score = 0.35;
    Box far_off = car;  // a false positive far from everything
    far_off.translation = {500.0, 500.0, 1.0};
    far_off.velocity = {0.0, 0.0};
    far_off.score = 0.15;
    boxes[k] = {car, duplicate, far_off};  // the pedestrian is never detected
  }
  const auto stats = measure_detector(sweep::DetectionStore::from_boxes(frames_of(gt), boxes), gt);
  const ClassStats& car = stats.classes[class_index(ObjectClass::car)];
  EXPECT_EQ(stats.samples, n);
  EXPECT_EQ(car.gt, n);
  EXPECT_EQ(car.true_positives, n);
  EXPECT_EQ(car.detections, 3 * n);
  EXPECT_NEAR(car.position.sigma(), 0.3, 0.3 * 0.04);
  EXPECT_NEAR(car.position.bias_x(), 0.0, 0.02);
  EXPECT_NEAR(car.velocity.sigma(), 0.8, 0.8 * 0.04);
  EXPECT_NEAR(car.duplicate_rate(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(car.zero_velocity_rate(), 1.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(car.recall(), 1.0);
  // Precision by score: the 0.9 boxes are all true positives, the 0.35 and 0.15 ones none.
  EXPECT_DOUBLE_EQ(car.by_score[9].precision(), 1.0);
  EXPECT_DOUBLE_EQ(car.by_score[3].precision(), 0.0);
  EXPECT_EQ(car.by_score[1].detections, n);
  const ClassStats& ped = stats.classes[class_index(ObjectClass::pedestrian)];
  EXPECT_EQ(ped.gt, n);
  EXPECT_DOUBLE_EQ(ped.recall(), 0.0);
  // The pedestrian stands 20 m from the ego (at the origin): range bin 2 holds all its GT boxes.
  EXPECT_EQ(ped.by_range[2].gt, n);
}

TEST(MeasureDetector, ABoxOfAnotherClassOrBeyondTwoMetresIsNoMatch) {
  const auto gt = two_objects(2);
  Box truck;
  truck.name = ObjectClass::truck;
  truck.translation = {10.0, 5.0, 1.0};
  truck.score = 0.8;
  Box car;
  car.name = ObjectClass::car;
  car.translation = {12.01, 5.0, 1.0};
  car.score = 0.8;
  const auto stats =
      measure_detector(sweep::DetectionStore::from_boxes(frames_of(gt), {{truck, car}, {}}), gt);
  EXPECT_EQ(stats.classes[class_index(ObjectClass::car)].true_positives, 0u);
  EXPECT_EQ(stats.classes[class_index(ObjectClass::truck)].true_positives, 0u);
}

}  // namespace
}  // namespace scoretrack::tune
