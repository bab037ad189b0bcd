// The worked examples of eval.md section 15 (re-computed there with the devkit itself).
#include <gtest/gtest.h>

#include <cmath>

#include "eval_test_support.hpp"

namespace scoretrack::eval {
namespace {

using testing::car;
using testing::make_scene;
using testing::Pt;

EvalResult run(const std::vector<SceneTracks>& scenes, MotmetricsCompat compat = MotmetricsCompat::v1_4) {
  EvalOptions o;
  o.threads = 1;
  o.compat = compat;
  return evaluate_tracks(scenes, default_eval_config(), o);
}

// 15.1: P = 8 GT boxes, 5 matches with scores 0.9, 0.8, 0.8, 0.6, 0.3.
TEST(WorkedExamples, ThresholdsInterpolateTheTpScoresOverTheRecallGrid) {
  std::vector<Pt> gt, pred;
  const double scores[] = {0.9, 0.8, 0.8, 0.6, 0.3};
  for (std::uint32_t i = 0; i < 8; ++i) gt.push_back({0, 10.0 * i, 0, i});
  for (std::uint32_t i = 0; i < 5; ++i) pred.push_back({0, 10.0 * i, 0.5, i, scores[i]});
  const auto scenes = std::vector{make_scene(1, gt, pred)};
  const EvalConfig cfg = default_eval_config();  // ClassEvaluation keeps a reference to it
  ClassEvaluation ev(scenes, ObjectClass::car, cfg, MotmetricsCompat::v1_4);
  ev.compute_thresholds();
  const auto& th = ev.thresholds();  // array order: entry 39 - m for grid index m
  ASSERT_EQ(th.size(), 40u);
  auto at = [&](int m) { return th[39 - m]; };
  EXPECT_EQ(at(0), 0.9);
  EXPECT_EQ(at(1), 0.9);
  EXPECT_NEAR(at(2), 0.883077, 1e-6);
  for (int m = 7; m <= 11; ++m) EXPECT_EQ(at(m), 0.8) << m;
  EXPECT_NEAR(at(12), 0.796923, 1e-6);
  EXPECT_NEAR(at(13), 0.76, 1e-12);
  EXPECT_NEAR(at(22), 0.341538, 1e-6);
  for (int m = 23; m < 40; ++m) EXPECT_TRUE(std::isnan(at(m))) << m;
  EXPECT_EQ(ev.distinct_thresholds().size(), 18u);
  EXPECT_NEAR(ev.recall_targets()[39], 0.1, 1e-15);
  EXPECT_EQ(ev.recall_targets()[0], 1.0);
}

// 15.2: a complete class with a switch, a miss at 2.5 m, a never-detected object and a false track.
SceneTracks complete_class_scene() {
  std::vector<Pt> gt, pred;
  for (int t = 0; t < 5; ++t) {
    gt.push_back({t, double(t), 0, 0});
    gt.push_back({t, 0, 6, 1});
    if (t >= 2) gt.push_back({t, 10, 0, 2});
    if (t <= 2)
      pred.push_back({t, t + 0.3, 0, 0, 0.9});
    else
      pred.push_back({t, t - 0.2, 0, 3, 0.7});
    pred.push_back({t, t == 2 ? 2.5 : 0.5, 6, 1, 0.6});
    if (t == 1 || t == 2) pred.push_back({t, 20, 20, 2, 0.8});
  }
  return make_scene(5, gt, pred);
}

TEST(WorkedExamples, CompleteClassMatchesTheDevkitTable) {
  const auto r = run({complete_class_scene()});
  const auto& md = r.details[class_index(ObjectClass::car)];
  for (int t = 0; t < 17; ++t) EXPECT_TRUE(std::isnan(md.confidence[t])) << t;
  for (int t = 17; t <= 26; ++t) {
    EXPECT_EQ(md.confidence[t], 0.6) << t;
    EXPECT_EQ(md[Metric::tp][t], 8);
    EXPECT_EQ(md[Metric::ids][t], 1);
    EXPECT_EQ(md[Metric::fp][t], 3);
    EXPECT_EQ(md[Metric::fn][t], 4);
    EXPECT_DOUBLE_EQ(md[Metric::motar][t], 0.625);
    EXPECT_NEAR(md[Metric::mota][t], 5.0 / 13, 1e-12);
    EXPECT_NEAR(md[Metric::motp][t], 0.36666666666, 1e-9);
    EXPECT_NEAR(md[Metric::recall][t], 9.0 / 13, 1e-12);
  }
  for (int t = 27; t <= 29; ++t) {
    EXPECT_EQ(md[Metric::tp][t], 4) << t;
    EXPECT_EQ(md[Metric::ids][t], 1);
    EXPECT_EQ(md[Metric::fp][t], 2);
    EXPECT_DOUBLE_EQ(md[Metric::motar][t], 0.5);
    EXPECT_NEAR(md[Metric::motp][t], 0.26, 1e-12);
  }
  // Entry 30: the round(12) grid puts the threshold just above 0.7, excluding track "4".
  EXPECT_GT(md.confidence[30], 0.7);
  EXPECT_LT(md.confidence[30], 0.7 + 1e-11);
  EXPECT_EQ(md[Metric::tp][30], 3);
  EXPECT_EQ(md[Metric::ids][30], 0);
  EXPECT_EQ(md[Metric::fp][30], 2);
  EXPECT_NEAR(md[Metric::motar][30], 1.0 / 3, 1e-12);
  for (int t = 32; t < 40; ++t) {
    EXPECT_EQ(md[Metric::fp][t], 0) << t;
    EXPECT_DOUBLE_EQ(md[Metric::motar][t], 1.0);
    EXPECT_NEAR(md[Metric::mota][t], 3.0 / 13, 1e-12);
  }
  for (int t = 34; t < 40; ++t) EXPECT_EQ(md.confidence[t], 0.9);

  EXPECT_NEAR(car(r, Metric::amota), 0.410417, 1e-6);
  EXPECT_NEAR(car(r, Metric::amotp), 1.036167, 1e-6);
  EXPECT_NEAR(car(r, Metric::mota), 0.384615, 1e-6);
  EXPECT_DOUBLE_EQ(car(r, Metric::motar), 0.625);
  EXPECT_NEAR(car(r, Metric::motp), 0.366667, 1e-6);
  EXPECT_NEAR(car(r, Metric::recall), 0.692308, 1e-6);
  EXPECT_EQ(car(r, Metric::gt), 13);
  EXPECT_EQ(car(r, Metric::tp), 8);
  EXPECT_EQ(car(r, Metric::fp), 3);
  EXPECT_EQ(car(r, Metric::fn), 4);
  EXPECT_EQ(car(r, Metric::ids), 1);
  EXPECT_EQ(car(r, Metric::frag), 1);
  EXPECT_EQ(car(r, Metric::mt), 2);
  EXPECT_EQ(car(r, Metric::ml), 1);
  EXPECT_DOUBLE_EQ(car(r, Metric::faf), 60);
  EXPECT_EQ(car(r, Metric::tid), 0);
  EXPECT_EQ(car(r, Metric::lgd), 0.25);
  // Classes without GT stay NaN and out of the means.
  EXPECT_TRUE(std::isnan(r.label(Metric::amota, ObjectClass::bus)));
  EXPECT_NEAR(r.overall(Metric::amota), 0.410417, 1e-6);
  EXPECT_EQ(r.overall(Metric::tp), 8);
}

// 15.3: which earlier correspondence is carried forward (motmetrics 1.4.0 versus <= 1.2).
SceneTracks carry_forward_scene() {
  std::vector<Pt> gt, pred;
  const double h1[] = {0.1, 3.5, 3.5, 3.4};
  for (int t = 0; t < 4; ++t) {
    gt.push_back({t, double(t), 0, 0});
    pred.push_back({t, h1[t], 0, 0, 0.5});
  }
  pred.push_back({2, 2.5, 0, 1, 0.5});
  pred.push_back({3, 3.1, 0, 1, 0.5});
  return make_scene(4, gt, pred);
}

TEST(WorkedExamples, CarryForwardOnlyFromThePreviousUpdateInMotmetrics14) {
  const auto r = run({carry_forward_scene()}, MotmetricsCompat::v1_4);
  EXPECT_EQ(car(r, Metric::tp), 2);
  EXPECT_EQ(car(r, Metric::ids), 1);
  EXPECT_EQ(car(r, Metric::fp), 3);
  EXPECT_EQ(car(r, Metric::fn), 1);
  EXPECT_NEAR(car(r, Metric::motp), 0.7 / 3, 1e-9);
  EXPECT_NEAR(car(r, Metric::amotp), 1.205, 5e-4);
}

TEST(WorkedExamples, CarryForwardFromAnyEarlierPairingInMotmetrics11) {
  const auto r = run({carry_forward_scene()}, MotmetricsCompat::v1_1);
  EXPECT_EQ(car(r, Metric::tp), 3);
  EXPECT_EQ(car(r, Metric::ids), 0);
  EXPECT_EQ(car(r, Metric::fp), 3);
  EXPECT_EQ(car(r, Metric::fn), 1);
  EXPECT_NEAR(car(r, Metric::motp), 2.0 / 3, 1e-9);
  EXPECT_NEAR(car(r, Metric::amotp), 1.033, 5e-4);
}

// 15.5: GT without any usable prediction: every entry at its worst value.
TEST(WorkedExamples, NoUsablePredictionGivesTheWorstValues) {
  for (const bool far_track : {false, true}) {
    std::vector<Pt> gt, pred;
    for (int t = 0; t < 4; ++t) {
      gt.push_back({t, double(t), 0, 0});
      if (far_track) pred.push_back({t, 100, 100, 0, 0.9});
    }
    const auto r = run({make_scene(4, gt, pred)});
    EXPECT_EQ(car(r, Metric::amota), 0.0);
    EXPECT_EQ(car(r, Metric::amotp), 2.0);
    EXPECT_EQ(car(r, Metric::mota), 0.0);
    EXPECT_EQ(car(r, Metric::motar), 0.0);
    EXPECT_EQ(car(r, Metric::motp), 2.0);
    EXPECT_EQ(car(r, Metric::recall), 0.0);
    EXPECT_EQ(car(r, Metric::gt), 4);
    EXPECT_EQ(car(r, Metric::tp), 0);
    EXPECT_EQ(car(r, Metric::fn), 4);
    EXPECT_TRUE(std::isnan(car(r, Metric::fp)));
    EXPECT_TRUE(std::isnan(car(r, Metric::ids)));
    EXPECT_TRUE(std::isnan(car(r, Metric::frag)));
    EXPECT_EQ(car(r, Metric::mt), 0);
    EXPECT_EQ(car(r, Metric::ml), 1);
    EXPECT_EQ(car(r, Metric::faf), 500);
    EXPECT_EQ(car(r, Metric::tid), 20);
    EXPECT_EQ(car(r, Metric::lgd), 20);
    const auto& md = r.details[class_index(ObjectClass::car)];
    for (double v : md.recall_hypo) EXPECT_TRUE(std::isnan(v));
    // numpy dtypes of the devkit's [worst] * n lists: ints where the config or len() gives an int.
    for (const auto m : {Metric::gt, Metric::fn, Metric::ml, Metric::faf, Metric::tid, Metric::lgd})
      EXPECT_TRUE(md.integral[metric_index(m)]) << metric_name(m);
    for (const auto m : {Metric::mota, Metric::motp, Metric::tp, Metric::mt, Metric::fp, Metric::ids})
      EXPECT_FALSE(md.integral[metric_index(m)]) << metric_name(m);
    // NaN FP/IDS/FRAG add nothing to the sums.
    EXPECT_EQ(r.overall(Metric::fp), 0.0);
  }
}

// 15.7: the devkit's own unit-test expectations (tests/test_algo.py), tracks given directly.
struct DevkitCase {
  std::vector<Pt> gt, pred;
};

DevkitCase devkit_base() {
  DevkitCase c;
  for (int t = 0; t < 4; ++t) {
    c.gt.push_back({t, 0, 0, 0});
    c.pred.push_back({t, 0, 0, 0, 0.5});
  }
  return c;
}

TEST(WorkedExamples, DevkitIdenticalPredictionsArePerfectAtEveryEntry) {
  const auto c = devkit_base();
  const auto r = run({make_scene(4, c.gt, c.pred)});
  const auto& md = r.details[class_index(ObjectClass::car)];
  for (int t = 0; t < 40; ++t) {
    EXPECT_EQ(md[Metric::tp][t], 4);
    EXPECT_EQ(md[Metric::fn][t], 0);
    EXPECT_EQ(md[Metric::fp][t], 0);
    EXPECT_EQ(md[Metric::lgd][t], 0);
    EXPECT_EQ(md[Metric::tid][t], 0);
    EXPECT_EQ(md[Metric::frag][t], 0);
    EXPECT_EQ(md[Metric::ids][t], 0);
  }
  EXPECT_EQ(car(r, Metric::amota), 1.0);
  EXPECT_EQ(car(r, Metric::amotp), 0.0);
}

TEST(WorkedExamples, DevkitMissingFrameIsAFragmentWithoutInterpolation) {
  auto c = devkit_base();
  c.pred.erase(c.pred.begin() + 1);
  const auto r = run({make_scene(4, c.gt, c.pred)});
  const auto& md = r.details[class_index(ObjectClass::car)];
  int first = 0;
  while (std::isnan(md.confidence[first])) ++first;
  for (int t = 0; t < first; ++t) EXPECT_GT(md.recall_hypo[t], 0.75);
  EXPECT_LE(md.recall_hypo[first], 0.75);
  EXPECT_EQ(md[Metric::tp][first], 3);
  EXPECT_EQ(md[Metric::fp][first], 0);
  EXPECT_EQ(md[Metric::fn][first], 1);
  EXPECT_EQ(md[Metric::lgd][first], 0.5);
  EXPECT_EQ(md[Metric::tid][first], 0);
  EXPECT_EQ(md[Metric::frag][first], 1);
  EXPECT_EQ(md[Metric::ids][first], 0);
}

TEST(WorkedExamples, DevkitLateStartCountsInTidAndLgd) {
  auto c = devkit_base();
  c.pred.erase(c.pred.begin(), c.pred.begin() + 3);
  const auto r = run({make_scene(4, c.gt, c.pred)});
  EXPECT_EQ(car(r, Metric::tp), 1);
  EXPECT_EQ(car(r, Metric::fn), 3);
  EXPECT_EQ(car(r, Metric::lgd), 1.5);
  EXPECT_EQ(car(r, Metric::tid), 1.5);
  EXPECT_EQ(car(r, Metric::frag), 0);
  EXPECT_EQ(car(r, Metric::ids), 0);
}

TEST(WorkedExamples, DevkitOneWrongIdCostsTwoSwitches) {
  auto c = devkit_base();
  c.pred[2].id = 1;
  for (const auto compat : {MotmetricsCompat::v1_4, MotmetricsCompat::v1_1}) {
    const auto r = run({make_scene(4, c.gt, c.pred)}, compat);
    EXPECT_EQ(car(r, Metric::tp), 2);
    EXPECT_EQ(car(r, Metric::ids), 2);
    EXPECT_EQ(car(r, Metric::fp), 0);
    EXPECT_EQ(car(r, Metric::fn), 0);
  }
}

TEST(WorkedExamples, DevkitMissingGtFrameMakesAFalsePositive) {
  auto c = devkit_base();
  c.gt.erase(c.gt.begin() + 1);
  const auto r = run({make_scene(4, c.gt, c.pred)});
  EXPECT_EQ(car(r, Metric::tp), 3);
  EXPECT_EQ(car(r, Metric::fp), 1);
  EXPECT_EQ(car(r, Metric::lgd), 0.5);
}

}  // namespace
}  // namespace scoretrack::eval
