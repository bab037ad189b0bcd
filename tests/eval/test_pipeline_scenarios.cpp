// Hand-computed scenarios through the whole in-memory pipeline: filters, track means, interpolation.
#include <gtest/gtest.h>

#include <cmath>

#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/evaluate.hpp"

namespace scoretrack::eval {
namespace {

// One scene of `frames` samples 0.5 s apart, ego at the origin.
struct Scenario {
  GroundTruth gt;
  TrackingResults results;
  explicit Scenario(int frames, std::vector<std::int64_t> timestamps = {}) {
    gt.split = "test-scenario";
    GtScene scene{"scene-token", "scene-0001", {}};
    for (int f = 0; f < frames; ++f) {
      GtSample s;
      s.token = "sample-" + std::to_string(f);
      s.timestamp = timestamps.empty() ? 1'000'000 + 500'000LL * f : timestamps[f];
      scene.samples.push_back(s);
      results.samples[s.token];
    }
    gt.scenes.push_back(scene);
    gt.build_index();
  }
  GtSample& sample(int f) { return gt.scenes[0].samples[f]; }
  void add_gt(int f, double x, double y, const std::string& instance, ObjectClass c = ObjectClass::car,
              int pts = 5, double z = 0.0) {
    GtBox b;
    b.translation = {x, y, z};
    b.size = {1, 1, 1};
    b.name = c;
    b.instance_token = instance;
    b.num_pts = pts;
    sample(f).boxes.push_back(b);
  }
  void add_pred(int f, double x, double y, const std::string& id, double score,
                ObjectClass c = ObjectClass::car, double z = 0.0, int num_pts = -1) {
    TrackBox b;
    b.translation = {x, y, z};
    b.tracking_id = id;
    b.name = c;
    b.score = score;
    b.num_pts = num_pts;
    results.samples[sample(f).token].push_back(b);
  }
  EvalResult run(MotmetricsCompat compat = MotmetricsCompat::v1_4) {
    const EvalConfig cfg = default_eval_config();
    validate_tracking_results(results, gt, cfg, "scenario");
    EvalOptions o;
    o.threads = 2;
    o.compat = compat;
    return evaluate(gt, results, cfg, o);
  }
  std::vector<SceneTracks> tracks() { return build_scene_tracks(gt, results, default_eval_config()); }
};

double car(const EvalResult& r, Metric m) {
  return r.label(m, ObjectClass::car);
}

TEST(PipelineScenarios, PerfectSubmissionScoresOne) {
  Scenario s(5);
  for (int f = 0; f < 5; ++f) {
    s.add_gt(f, 10 + f, 0, "a");
    s.add_gt(f, 0, 10 + f, "b", ObjectClass::pedestrian);
    s.add_pred(f, 10 + f, 0, "1", 0.9);
    s.add_pred(f, 0, 10 + f, "2", 0.4, ObjectClass::pedestrian);
  }
  const auto r = s.run();
  EXPECT_EQ(r.overall(Metric::amota), 1.0);
  EXPECT_EQ(r.overall(Metric::amotp), 0.0);
  EXPECT_EQ(r.overall(Metric::tp), 10);
  EXPECT_EQ(r.overall(Metric::fp), 0);
  EXPECT_EQ(r.overall(Metric::mt), 2);
  EXPECT_TRUE(std::isnan(r.label(Metric::amota, ObjectClass::truck)));
}

// 15.4: surviving GT boxes at T0 (x=0) and T3 (x=3); the devkit's weight puts x=2 at T1 and x=1 at T2.
TEST(PipelineScenarios, InterpolationAcrossAGapUsesTheDevkitsMirroredWeight) {
  Scenario s(4, {1'000'000, 1'500'000, 2'000'000, 2'500'000});
  s.add_gt(0, 0, 0, "a");
  s.add_gt(1, 1, 0, "a", ObjectClass::car, 0);  // zero points: removed, re-created by interpolation
  s.add_gt(2, 2, 0, "a", ObjectClass::car, 0);
  s.add_gt(3, 3, 0, "a");
  for (int f = 0; f < 4; ++f) s.add_pred(f, f, 0, "1", 0.5);  // the true positions
  const auto t = s.tracks();
  ASSERT_EQ(t[0].gt[1].size(), 1u);
  EXPECT_DOUBLE_EQ(t[0].gt[1][0].x, 2.0);
  EXPECT_DOUBLE_EQ(t[0].gt[2][0].x, 1.0);
  const auto r = s.run();
  EXPECT_EQ(car(r, Metric::tp), 4);
  EXPECT_NEAR(car(r, Metric::motp), 0.5, 1e-12);  // (0 + 1 + 1 + 0) / 4
}

TEST(PipelineScenarios, SkippedPredictionFramesAreInterpolatedWithTheTrackMean) {
  Scenario s(3);
  for (int f = 0; f < 3; ++f) s.add_gt(f, f, 0, "a");
  s.add_pred(0, 0, 0, "1", 0.2);
  s.add_pred(2, 2, 0, "1", 0.6);
  const auto t = s.tracks();
  ASSERT_EQ(t[0].pred[1].size(), 1u);
  EXPECT_DOUBLE_EQ(t[0].pred[1][0].x, 1.0);
  EXPECT_NEAR(t[0].pred[1][0].score, 0.4, 1e-15);
  EXPECT_NEAR(t[0].pred[0][0].score, 0.4, 1e-15);
  const auto r = s.run();
  EXPECT_EQ(car(r, Metric::tp), 3);
  EXPECT_EQ(car(r, Metric::frag), 0);
}

TEST(PipelineScenarios, BoxesAtOrBeyondTheClassRangeAreRemoved) {
  Scenario s(2);
  for (int f = 0; f < 2; ++f) {
    s.add_gt(f, 30, 40, "at-range");  // exactly 50 m: removed (strict <)
    s.add_gt(f, 49.9, 0, "inside");
    s.add_pred(f, 30, 40, "1", 0.9);  // removed as well: no FP
    s.add_pred(f, 49.9, 0, "2", 0.9);
    s.add_gt(f, 0, 40, "ped-at-range", ObjectClass::pedestrian);  // pedestrians: 40 m
  }
  const auto r = s.run();
  EXPECT_EQ(car(r, Metric::gt), 2);
  EXPECT_EQ(car(r, Metric::fp), 0);
  EXPECT_EQ(car(r, Metric::tp), 2);
  EXPECT_TRUE(std::isnan(r.label(Metric::gt, ObjectClass::pedestrian)));
}

TEST(PipelineScenarios, ZeroPointGtBoxesAreRemovedButPredictionsAreNot) {
  Scenario s(2);
  s.add_gt(0, 5, 0, "a", ObjectClass::car, 0);
  s.add_gt(1, 5, 0, "a", ObjectClass::car, 0);
  s.add_gt(0, 20, 0, "b");
  s.add_gt(1, 20, 0, "b");
  s.add_pred(0, 5, 0, "1", 0.9);
  s.add_pred(1, 5, 0, "1", 0.9);
  s.add_pred(0, 20, 0, "2", 0.9);
  s.add_pred(1, 20, 0, "2", 0.9);
  s.add_pred(0, 30, 0, "3", 0.9, ObjectClass::car, 0.0, 0);  // a prediction that says num_pts 0: removed
  const auto r = s.run();
  EXPECT_EQ(car(r, Metric::gt), 2);
  EXPECT_EQ(car(r, Metric::tp), 2);
  EXPECT_EQ(car(r, Metric::fp), 2);  // track 1 matches nothing any more
}

TEST(PipelineScenarios, BicyclesInsideARackAreRemovedOnBothSides) {
  Scenario s(2);
  for (int f = 0; f < 2; ++f) {
    // A rack rotated by 90 degrees about z: 3 m long along y, 2 m wide along x, 1.5 m high.
    s.sample(f).racks.push_back({{10, 10, 0.5}, {2, 3, 1.5}, {std::sqrt(0.5), 0, 0, std::sqrt(0.5)}});
    s.add_gt(f, 10.9, 11.4, "in-rack", ObjectClass::bicycle, 5, 0.5);   // |dx| 0.9 < 1, |dy| 1.4 < 1.5
    s.add_gt(f, 11.4, 10.0, "beside", ObjectClass::bicycle, 5, 0.5);    // |dx| 1.4 > 1: kept
    s.add_gt(f, 10.0, 10.0, "car-in-rack", ObjectClass::car, 5, 0.5);   // only bicycles/motorcycles
    s.add_pred(f, 10.2, 11.2, "1", 0.9, ObjectClass::bicycle, 0.5);     // removed: no FP
    s.add_pred(f, 10.1, 10.1, "2", 0.9, ObjectClass::motorcycle, 1.4);  // above the rack: kept (FP)
    s.add_pred(f, 11.4, 10.0, "3", 0.8, ObjectClass::bicycle, 0.5);
    s.add_pred(f, 10.0, 10.0, "4", 0.8, ObjectClass::car, 0.5);
  }
  const auto r = s.run();
  EXPECT_EQ(r.label(Metric::gt, ObjectClass::bicycle), 2);
  EXPECT_EQ(r.label(Metric::tp, ObjectClass::bicycle), 2);
  EXPECT_EQ(r.label(Metric::fp, ObjectClass::bicycle), 0);
  EXPECT_EQ(car(r, Metric::tp), 2);
  EXPECT_TRUE(std::isnan(r.label(Metric::gt, ObjectClass::motorcycle)));  // no motorcycle GT: NaN anyway
  EXPECT_TRUE(
      point_in_box({10.9, 11.4, 0.5}, {10, 10, 0.5}, {2, 3, 1.5}, {std::sqrt(0.5), 0, 0, std::sqrt(0.5)}));
  EXPECT_FALSE(
      point_in_box({10.1, 10.1, 1.4}, {10, 10, 0.5}, {2, 3, 1.5}, {std::sqrt(0.5), 0, 0, std::sqrt(0.5)}));
  EXPECT_TRUE(point_in_box({11, 10, 0.5}, {10, 10, 0.5}, {2, 2, 1.5}, {1, 0, 0, 0}));  // faces inclusive
}

TEST(PipelineScenarios, DistanceOfExactlyTwoMetresIsNotAMatch) {
  Scenario s(1);
  s.add_gt(0, 0, 0, "a");
  s.add_gt(0, 10, 0, "b");
  s.add_pred(0, 2.0, 0, "1", 0.9);
  s.add_pred(0, 11.999, 0, "2", 0.9);
  const auto r = s.run();
  EXPECT_EQ(car(r, Metric::tp), 1);
  EXPECT_EQ(car(r, Metric::fp), 1);
  EXPECT_EQ(car(r, Metric::fn), 1);
}

TEST(PipelineScenarios, TiedScoresGiveOneThresholdEvaluatedOnce) {
  Scenario s(2);
  for (int f = 0; f < 2; ++f) {
    for (int k = 0; k < 4; ++k) s.add_gt(f, 10.0 * k, 0, "g" + std::to_string(k));
    s.add_pred(f, 0, 0, "1", 0.5);
    s.add_pred(f, 10, 0, "2", 0.5);
    s.add_pred(f, 20, 0, "3", 0.5);
    s.add_pred(f, 25, 5, "4", 0.5);  // a false track with the same score
  }
  const auto r = s.run();
  const auto& md = r.details[class_index(ObjectClass::car)];
  // 6 TP scores of 0.5 over 8 GT boxes: recall up to 0.75; every achieved entry has threshold 0.5.
  int achieved = 0;
  for (int t = 0; t < 40; ++t) {
    if (std::isnan(md.confidence[t])) continue;
    ++achieved;
    EXPECT_EQ(md.confidence[t], 0.5);
    EXPECT_EQ(md[Metric::fp][t], 2);  // score exactly at the threshold is kept
  }
  EXPECT_EQ(achieved, 40 - 11);  // targets 0.1 ... 0.7538 reachable; 11 above 0.75
  EXPECT_EQ(car(r, Metric::tp), 6);
  EXPECT_NEAR(car(r, Metric::amota), (1 - 2.0 / 6) * 29 / 40, 1e-12);
}

TEST(PipelineScenarios, OneTrackingIdOverTwoClassesSharesOneMeanScore) {
  Scenario s(2);
  s.add_gt(0, 0, 0, "a");
  s.add_gt(1, 0, 0, "a");
  s.add_pred(0, 0, 0, "1", 0.9);
  s.add_pred(1, 30, 30, "1", 0.1, ObjectClass::truck);
  const auto t = s.tracks();
  EXPECT_NEAR(t[0].pred[0][0].score, 0.5, 1e-15);
  EXPECT_NEAR(t[0].pred[1][0].score, 0.5, 1e-15);
}

TEST(PipelineScenarios, ValidationRejectsBadSubmissions) {
  const EvalConfig cfg = default_eval_config();
  {
    Scenario s(2);
    s.add_gt(0, 0, 0, "a");
    EXPECT_THROW(validate_tracking_results(s.results, s.gt, cfg, "r.json"), InputError);  // no box at all
  }
  {
    Scenario s(2);
    s.add_pred(0, 0, 0, "1", 0.5);
    s.results.samples.erase("sample-1");
    EXPECT_THROW(validate_tracking_results(s.results, s.gt, cfg, "r.json"), InputError);  // missing sample
  }
  {
    Scenario s(2);
    s.add_pred(0, 0, 0, "1", 0.5);
    s.results.samples["elsewhere"];
    EXPECT_THROW(validate_tracking_results(s.results, s.gt, cfg, "r.json"), InputError);  // not in split
    s.gt.custom_split = true;
    EXPECT_NO_THROW(validate_tracking_results(s.results, s.gt, cfg, "r.json"));
  }
  {
    Scenario s(2);
    s.add_pred(0, 0, 0, "1", std::nan(""));
    EXPECT_THROW(validate_tracking_results(s.results, s.gt, cfg, "r.json"), InputError);  // NaN score
  }
  {
    Scenario s(1);
    for (int i = 0; i < 501; ++i) s.add_pred(0, i, 0, std::to_string(i), 0.5);
    EXPECT_THROW(validate_tracking_results(s.results, s.gt, cfg, "r.json"), InputError);  // > 500 boxes
  }
  {
    Scenario s(1);
    s.add_pred(0, 0, 0, "1", 0.5, ObjectClass::barrier);
    EXPECT_THROW(validate_tracking_results(s.results, s.gt, cfg, "r.json"),
                 InputError);  // not a tracking class
  }
}

TEST(PipelineScenarios, ResultsDoNotDependOnTheThreadCount) {
  Scenario s(6);
  for (int f = 0; f < 6; ++f) {
    for (int k = 0; k < 5; ++k)
      s.add_gt(f, 8.0 * k + 0.3 * f, 2.0 * k, "g" + std::to_string(k), static_cast<ObjectClass>(k));
    for (int k = 0; k < 5; ++k) {
      if ((f + k) % 4 == 0) continue;
      s.add_pred(f, 8.0 * k + 0.3 * f + 0.1 * k, 2.0 * k, "t" + std::to_string(k + (f > 3 ? 10 : 0)),
                 0.1 * (k + 1), static_cast<ObjectClass>(k));
    }
  }
  const EvalConfig cfg = default_eval_config();
  EvalOptions one, many;
  one.threads = 1;
  many.threads = 5;
  const auto a = evaluate(s.gt, s.results, cfg, one);
  const auto b = evaluate(s.gt, s.results, cfg, many);
  for (std::size_t m = 0; m < kNumMetrics; ++m) {
    for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
      const double x = a.label_metrics[m][c], y = b.label_metrics[m][c];
      EXPECT_TRUE((std::isnan(x) && std::isnan(y)) || x == y) << kMetricNames[m] << " " << kClassNames[c];
    }
  }
}

}  // namespace
}  // namespace scoretrack::eval
