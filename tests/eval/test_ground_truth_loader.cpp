// Ground truth from tiny nuScenes table sets, and the full pipeline on eval.md 15.6.
#include <gtest/gtest.h>

#include <cmath>

#include "fake_nuscenes.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/evaluate.hpp"
#include "scoretrack/eval/table_stream.hpp"

namespace scoretrack::eval {
namespace {

using namespace testing;

GtLoadRequest mini_request(const TempDir& dir) {
  return {dir.path(), "v1.0-mini", "mysplit", {}};
}

TEST(GroundTruthLoader, ReadsSamplesEgoPosesBoxesAndRacks) {
  TempDir dir;
  const FakeDb db = synthetic_database();
  db.write(dir.path() / "v1.0-mini");
  const GroundTruth gt = load_ground_truth(mini_request(dir));
  ASSERT_EQ(gt.scenes.size(), 1u);
  const GtScene& s = gt.scenes[0];
  EXPECT_EQ(s.name, "scene-9001");
  ASSERT_EQ(s.samples.size(), 6u);
  EXPECT_TRUE(gt.custom_split);
  EXPECT_EQ(gt.num_samples(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(s.samples[k].token, db.sample_token(0, k));
    EXPECT_EQ(s.samples[k].timestamp, 1'000'000 + 500'000 * k);
    // The LIDAR_TOP key frame's pose, not the camera's or a sweep's.
    EXPECT_EQ(s.samples[k].ego_translation[0], 100.0 + 5 * k);
    EXPECT_EQ(s.samples[k].racks.size(), 1u);
  }
  // Frame 0: I1, I2, I3, I4, I5 (the animal has no tracking class; the rack is separate), table order.
  ASSERT_EQ(s.samples[0].boxes.size(), 5u);
  EXPECT_EQ(s.samples[0].boxes[0].name, ObjectClass::car);
  EXPECT_EQ(s.samples[0].boxes[2].name, ObjectClass::bicycle);
  EXPECT_EQ(s.samples[0].boxes[4].name, ObjectClass::pedestrian);
  EXPECT_EQ(s.samples[2].boxes[0].num_pts, 0);
  EXPECT_EQ(s.samples[4].boxes[3].num_pts, 1);  // I5 in frame 4: one radar point (I4 has ended)
}

TEST(GroundTruthLoader, SyntheticDatabaseEndToEndMatchesTheDevkit) {
  TempDir dir;
  const FakeDb db = synthetic_database();
  db.write(dir.path() / "v1.0-mini");
  write_json(dir.path() / "results.json", synthetic_submission(db));
  const GroundTruth gt = load_ground_truth(mini_request(dir));
  const EvalConfig cfg = default_eval_config();
  const TrackingResults results = load_tracking_results(dir.path() / "results.json", gt, cfg);
  FilterCounts gc, pc;
  build_scene_tracks(gt, results, cfg, &gc, &pc);
  EXPECT_EQ(gc.total, 28u);                // I1 6, I2 6, I3 6, I4 4, I5 6
  EXPECT_EQ(gc.after_range, 22u);          // I2 beyond 50 m
  EXPECT_EQ(gc.after_points, 21u);         // I1 frame 2
  EXPECT_EQ(gc.after_racks, 15u);          // I3 inside the rack
  EXPECT_EQ(gc.after_interpolation, 16u);  // I1 frame 2 back
  EXPECT_EQ(pc.total, 35u);
  EXPECT_EQ(pc.after_range, 29u);          // c3
  EXPECT_EQ(pc.after_racks, 23u);          // b1
  EXPECT_EQ(pc.after_interpolation, 24u);  // c1 frame 3

  for (unsigned threads : {1u, 2u, 3u}) {
    EvalOptions opt;
    opt.threads = threads;
    const EvalResult r = evaluate(gt, results, cfg, opt);
    const auto L = [&](Metric m, ObjectClass c) { return r.label(m, c); };
    EXPECT_DOUBLE_EQ(L(Metric::amota, ObjectClass::bicycle), 1.0);
    EXPECT_NEAR(L(Metric::amotp, ObjectClass::bicycle), 0.1, 1e-9);
    EXPECT_EQ(L(Metric::tp, ObjectClass::bicycle), 4);
    EXPECT_DOUBLE_EQ(L(Metric::amota, ObjectClass::car), 1.0);
    EXPECT_NEAR(L(Metric::amotp, ObjectClass::car), 0.3, 1e-9);
    EXPECT_EQ(L(Metric::tp, ObjectClass::car), 6);
    EXPECT_EQ(L(Metric::fp, ObjectClass::car), 0);  // c2 (mean 0.3) lies below every threshold
    EXPECT_DOUBLE_EQ(L(Metric::amota, ObjectClass::pedestrian), 0.8);
    EXPECT_NEAR(L(Metric::amotp, ObjectClass::pedestrian), 0.56, 1e-9);
    EXPECT_NEAR(L(Metric::mota, ObjectClass::pedestrian), 5.0 / 6, 1e-12);
    EXPECT_EQ(L(Metric::tp, ObjectClass::pedestrian), 5);
    EXPECT_EQ(L(Metric::ids, ObjectClass::pedestrian), 1);
    for (auto c : {ObjectClass::bus, ObjectClass::motorcycle, ObjectClass::trailer, ObjectClass::truck}) {
      EXPECT_TRUE(std::isnan(L(Metric::amota, c)));
    }
    EXPECT_NEAR(r.overall(Metric::amota), 0.933333, 1e-6);
    EXPECT_NEAR(r.overall(Metric::amotp), 0.32, 1e-9);
    EXPECT_NEAR(r.overall(Metric::mota), 0.944444, 1e-6);
    EXPECT_NEAR(r.overall(Metric::gt), 16.0 / 3, 1e-12);
    EXPECT_EQ(r.overall(Metric::tp), 15);
    EXPECT_EQ(r.overall(Metric::fp), 0);
    EXPECT_EQ(r.overall(Metric::fn), 0);
    EXPECT_EQ(r.overall(Metric::ids), 1);
    EXPECT_EQ(r.overall(Metric::mt), 3);
    EXPECT_EQ(r.overall(Metric::ml), 0);
    EXPECT_EQ(r.overall(Metric::faf), 0);
    EXPECT_EQ(r.overall(Metric::tid), 0);
    EXPECT_EQ(r.overall(Metric::lgd), 0);
  }
}

TEST(GroundTruthLoader, MissingTableNamesTheTable) {
  TempDir dir;
  synthetic_database().write(dir.path() / "v1.0-mini");
  std::filesystem::remove(dir.path() / "v1.0-mini" / "ego_pose.json");
  try {
    load_ground_truth(mini_request(dir));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ego_pose.json"), std::string::npos) << e.what();
  }
}

TEST(GroundTruthLoader, MissingFieldNamesTableRecordAndField) {
  TempDir dir;
  const auto vdir = dir.path() / "v1.0-mini";
  synthetic_database().write(vdir);
  std::ifstream in(vdir / "sample_annotation.json");
  json anns = json::parse(in);
  anns[1].erase("num_radar_pts");
  write_json(vdir / "sample_annotation.json", anns);
  try {
    load_ground_truth(mini_request(dir));
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("sample_annotation.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find("record 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("num_radar_pts"), std::string::npos) << msg;
  }
}

TEST(GroundTruthLoader, SampleWithoutLidarKeyFrameIsAnError) {
  TempDir dir;
  const auto vdir = dir.path() / "v1.0-mini";
  const FakeDb db = synthetic_database();
  db.write(vdir);
  std::ifstream in(vdir / "sample_data.json");
  json sd = json::parse(in);
  json kept = json::array();
  for (const auto& r : sd)
    if (!(r["sample_token"] == db.sample_token(0, 4) && r["calibrated_sensor_token"] == tok("calib", 1)))
      kept.push_back(r);
  write_json(vdir / "sample_data.json", kept);
  EXPECT_THROW(load_ground_truth(mini_request(dir)), InputError);
}

TEST(GroundTruthLoader, BrokenSampleChainIsAnError) {
  TempDir dir;
  const auto vdir = dir.path() / "v1.0-mini";
  synthetic_database().write(vdir);
  std::ifstream in(vdir / "sample.json");
  json s = json::parse(in);
  s[2]["next"] = "nowhere";
  write_json(vdir / "sample.json", s);
  EXPECT_THROW(load_ground_truth(mini_request(dir)), InputError);
}

TEST(GroundTruthLoader, OfficialSplitNeedsAMatchingVersion) {
  TempDir dir;
  synthetic_database().write(dir.path() / "v1.0-mini");
  EXPECT_THROW(load_ground_truth({dir.path(), "v1.0-mini", "val", {}}), ConfigError);
}

TEST(GroundTruthLoader, ExplicitSceneListMustExist) {
  TempDir dir;
  synthetic_database().write(dir.path() / "v1.0-mini");
  EXPECT_EQ(load_ground_truth({dir.path(), "v1.0-mini", "", {"scene-9001"}}).num_samples(), 6u);
  EXPECT_THROW(load_ground_truth({dir.path(), "v1.0-mini", "", {"scene-0001"}}), InputError);
}

TEST(TableStream, StreamsRecordsAcrossSmallBatches) {
  TempDir dir;
  json arr = json::array();
  for (int i = 0; i < 1000; ++i)
    arr.push_back({{"token", tok("x", i)}, {"text", "a \"quoted\" ] } { [ string"}, {"v", i}});
  write_json(dir.path() / "t.json", arr);
  TableStream ts(dir.path() / "t.json", 1000);  // far smaller than the file: many batches
  std::int64_t sum = 0;
  std::size_t seen = 0;
  const auto n = ts.for_each([&](simdjson::ondemand::object& o, std::size_t i) {
    RecordReader r(o, ts.path(), i);
    EXPECT_EQ(r.string("token"), tok("x", int(i)));
    sum += r.integer("v");
    ++seen;
  });
  EXPECT_EQ(n, 1000u);
  EXPECT_EQ(seen, 1000u);
  EXPECT_EQ(sum, 999 * 1000 / 2);
}

TEST(TableStream, TruncatedTableIsAnError) {
  TempDir dir;
  std::ofstream(dir.path() / "t.json") << "[{\"token\": \"a\"}, {\"token\": ";
  TableStream ts(dir.path() / "t.json");
  EXPECT_THROW(ts.for_each([](simdjson::ondemand::object&, std::size_t) {}), InputError);
}

}  // namespace
}  // namespace scoretrack::eval
