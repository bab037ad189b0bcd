// The events file's boxes: sizes and yaws of the input boxes, and of the devkit's interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/event_log.hpp"

namespace scoretrack::eval {
namespace {

using json = nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

Quat yaw_quat(double yaw) {
  return {std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)};
}

// One scene of four samples 0.5 s apart, ego at the origin.
struct Scene {
  GroundTruth gt;
  TrackingResults results;
  Scene() {
    gt.split = "test-events";
    GtScene scene{"scene-token", "scene-0001", {}};
    for (int f = 0; f < 4; ++f) {
      GtSample s;
      s.token = "sample-" + std::to_string(f);
      s.timestamp = 1'000'000 + 500'000LL * f;
      scene.samples.push_back(s);
      results.samples[s.token];
    }
    gt.scenes.push_back(scene);
    gt.build_index();
  }
  void add_gt(int f, double x, Vec3 size, double yaw, int pts = 5) {
    GtBox b;
    b.translation = {x, 0.0, 0.0};
    b.size = size;
    b.rotation = yaw_quat(yaw);
    b.instance_token = "a";
    b.num_pts = pts;
    gt.scenes[0].samples[static_cast<std::size_t>(f)].boxes.push_back(b);
  }
  void add_pred(int f, double x, double y, Vec3 size, double yaw, const std::string& id, double score) {
    TrackBox b;
    b.translation = {x, y, 0.0};
    b.tracking_id = id;
    b.score = score;
    const std::string token = "sample-" + std::to_string(f);
    results.samples[token].push_back(b);
    results.shapes[token].push_back({size, yaw_quat(yaw)});
  }
  json events() {
    const EvalConfig cfg = default_eval_config();
    validate_tracking_results(results, gt, cfg, "scenario");
    const auto scenes = build_scene_tracks(gt, results, cfg, nullptr, nullptr, 1, true);
    EvalOptions o;
    o.threads = 1;
    const EvalResult r = evaluate_tracks(scenes, cfg, o);
    return json::parse(event_log_json(gt, scenes, r, cfg, {}));
  }
};

// Events of the scene by (frame index, type).
std::map<std::pair<int, std::string>, json> by_frame(const json& j) {
  std::map<std::pair<int, std::string>, json> out;
  for (const auto& f : j["scenes"][0]["frames"])
    for (const auto& e : f["events"]) out[{f["index"].get<int>(), e["type"].get<std::string>()}] = e;
  return out;
}

void expect_box(const json& e, const std::string& prefix, double width, double length, double yaw) {
  SCOPED_TRACE(prefix + " of " + e.dump());
  ASSERT_TRUE(e.contains(prefix + "_wl"));
  EXPECT_NEAR(e[prefix + "_wl"][0].get<double>(), width, 1e-12);
  EXPECT_NEAR(e[prefix + "_wl"][1].get<double>(), length, 1e-12);
  EXPECT_NEAR(e[prefix + "_yaw"].get<double>(), yaw, 1e-12);
}

TEST(EventLog, BoxesCarryTheInputSizeAndYawAndTheInterpolationOfBoth) {
  Scene s;
  // GT: boxes at T0 and T3; T1 and T2 have no points, so the devkit re-creates them by interpolation
  // with its mirrored weight r = (T3 - t) / (T3 - T0) on the right box: r = 2/3 at T1, 1/3 at T2.
  s.add_gt(0, 10.0, {2.0, 4.0, 1.5}, 0.0);
  s.add_gt(1, 11.0, {9.0, 9.0, 9.0}, 1.0, 0);
  s.add_gt(2, 12.0, {9.0, 9.0, 9.0}, 1.0, 0);
  s.add_gt(3, 13.0, {2.6, 5.2, 1.5}, kPi / 2);
  // Track 1 skips T2 (interpolated at r = 0.5); track 2 is one false positive at T0.
  s.add_pred(0, 10.0, 0.5, {1.9, 4.1, 1.6}, 0.1, "1", 0.8);
  s.add_pred(1, 11.0, 0.5, {2.1, 4.3, 1.6}, 0.5, "1", 0.8);
  s.add_pred(3, 13.0, 0.5, {2.3, 4.7, 1.6}, 1.5, "1", 0.8);
  s.add_pred(0, -20.0, 5.0, {0.7, 0.8, 1.7}, -2.5, "2", 0.9);
  const json j = s.events();
  EXPECT_EQ(j["format"], "scoretrack-events/2");
  auto ev = by_frame(j);
  for (int f = 0; f < 4; ++f) ASSERT_TRUE(ev.count({f, "match"})) << j.dump();
  ASSERT_TRUE(ev.count({0, "fp"})) << j.dump();

  // Input boxes: their own size and yaw.
  expect_box(ev[{0, "match"}], "gt", 2.0, 4.0, 0.0);
  expect_box(ev[{3, "match"}], "gt", 2.6, 5.2, kPi / 2);
  expect_box(ev[{0, "match"}], "track", 1.9, 4.1, 0.1);
  expect_box(ev[{1, "match"}], "track", 2.1, 4.3, 0.5);
  expect_box(ev[{3, "match"}], "track", 2.3, 4.7, 1.5);
  expect_box(ev[{0, "fp"}], "track", 0.7, 0.8, -2.5);
  // Interpolated GT: sizes (1 - r) L + r R, rotation slerp(L, R, r) (about z: yaw r * 90 degrees).
  expect_box(ev[{1, "match"}], "gt", 2.0 / 3 + 2.6 * 2 / 3, 4.0 / 3 + 5.2 * 2 / 3, kPi / 3);
  expect_box(ev[{2, "match"}], "gt", 2.0 * 2 / 3 + 2.6 / 3, 4.0 * 2 / 3 + 5.2 / 3, kPi / 6);
  const double x1 = ev[{1, "match"}]["gt_xy"][0].get<double>();
  EXPECT_NEAR(x1, 12.0, 1e-12);  // the mirrored position
  // Interpolated track box at T2: halfway between T1 and T3.
  expect_box(ev[{2, "match"}], "track", 2.2, 4.5, 1.0);
}

TEST(EventLog, FootprintsAreOnlyBuiltForTheEventsFile) {
  Scene s;
  s.add_gt(0, 10.0, {2.0, 4.0, 1.5}, 0.0);
  s.add_pred(0, 10.0, 0.5, {1.9, 4.1, 1.6}, 0.1, "1", 0.8);
  const EvalConfig cfg = default_eval_config();
  const auto plain = build_scene_tracks(s.gt, s.results, cfg);
  EXPECT_TRUE(plain[0].gt_footprints.empty());
  EXPECT_TRUE(plain[0].pred_footprints.empty());
  const EvalResult r = evaluate_tracks(plain, cfg);
  EXPECT_THROW(event_log_json(s.gt, plain, r, cfg, {}), Error);
  const auto detailed = build_scene_tracks(s.gt, s.results, cfg, nullptr, nullptr, 1, true);
  ASSERT_EQ(detailed[0].gt_footprints.size(), 4u);
  ASSERT_EQ(detailed[0].gt_footprints[0].size(), 1u);
  EXPECT_DOUBLE_EQ(detailed[0].gt_footprints[0][0].length, 4.0);
}

TEST(QuaternionSlerp, TakesTheShorterWayAndMatchesPyquaternionsBranches) {
  // 170 and -170 degrees: the dot product is negative, q0 is negated, the halfway yaw is 180 degrees.
  const double a = 170.0 * kPi / 180.0;
  EXPECT_NEAR(std::fabs(quaternion_yaw(quaternion_slerp(yaw_quat(a), yaw_quat(-a), 0.5))), kPi, 1e-12);
  // Nearly equal rotations (dot > 0.9995): normalised linear interpolation, close to the true angle.
  EXPECT_NEAR(quaternion_yaw(quaternion_slerp(yaw_quat(0.01), yaw_quat(0.03), 0.5)), 0.02, 1e-9);
  // The amount is clipped to [0, 1].
  EXPECT_NEAR(quaternion_yaw(quaternion_slerp(yaw_quat(0.0), yaw_quat(1.0), 1.5)), 1.0, 1e-12);
  // quaternion_yaw is the angle of the rotated x axis, also for a rotation that is not about z alone.
  const Quat tilted = {std::cos(0.3), std::sin(0.3), 0.0, 0.0};  // 0.6 rad about x: x axis unmoved
  EXPECT_NEAR(quaternion_yaw(tilted), 0.0, 1e-15);
  EXPECT_NEAR(quaternion_yaw({0.0, 0.0, 0.0, 2.0}), kPi, 1e-12);  // not normalised: 180 degrees about z
}

}  // namespace
}  // namespace scoretrack::eval
