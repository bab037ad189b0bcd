// The tables must load in the official devkit: every table present, tokens unique, foreign keys valid,
// chains consistent, one LIDAR_TOP key frame per sample, map records with log_tokens and mask files.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "scoretrack/io/splits.hpp"
#include "scoretrack/sim/simulate.hpp"
#include "sim_test_support.hpp"

namespace scoretrack::sim {
namespace {

using nlohmann::json;

class DatabaseTables : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(testing::fresh_dir("tables"));
    auto o = testing::small_options(*dir_, 3);
    o.scenes = 6;
    o.samples_per_scene = 15;
    simulate(o);
    tables_ = new std::map<std::string, json>;
    for (const char* t : {"category", "attribute", "visibility", "instance", "sensor", "calibrated_sensor",
                          "ego_pose", "log", "scene", "sample", "sample_data", "sample_annotation", "map"}) {
      (*tables_)[t] = testing::read_json(*dir_ / "v1.0-trainval" / (std::string(t) + ".json"));
    }
  }
  static void TearDownTestSuite() {
    delete tables_;
    delete dir_;
  }
  static const json& table(const std::string& name) { return tables_->at(name); }
  // token -> record of a table
  static std::map<std::string, json> index(const std::string& name) {
    std::map<std::string, json> out;
    for (const auto& r : table(name)) out[r.at("token").get<std::string>()] = r;
    return out;
  }
  static inline std::filesystem::path* dir_ = nullptr;
  static inline std::map<std::string, json>* tables_ = nullptr;
};

TEST_F(DatabaseTables, EveryTableIsAnArrayOfRecordsWithUniqueTokens) {
  for (const auto& [name, t] : *tables_) {
    ASSERT_TRUE(t.is_array()) << name;
    EXPECT_FALSE(t.empty()) << name;
    std::set<std::string> tokens;
    for (const auto& r : t) EXPECT_TRUE(tokens.insert(r.at("token").get<std::string>()).second) << name;
  }
  EXPECT_EQ(table("category").size(), 23u);
  EXPECT_EQ(table("attribute").size(), 8u);
  EXPECT_EQ(table("visibility").size(), 4u);
  EXPECT_EQ(table("sensor").size(), 12u);
  EXPECT_EQ(table("scene").size(), 6u);
  EXPECT_EQ(table("sample").size(), 90u);
}

TEST_F(DatabaseTables, ForeignKeysResolve) {
  const auto scenes = index("scene"), samples = index("sample"), data = index("sample_data"),
             poses = index("ego_pose"), calib = index("calibrated_sensor"), sensors = index("sensor"),
             instances = index("instance"), categories = index("category"), attributes = index("attribute"),
             visibility = index("visibility"), logs = index("log"), annotations = index("sample_annotation");
  for (const auto& s : table("scene")) EXPECT_TRUE(logs.count(s["log_token"].get<std::string>()));
  for (const auto& s : table("sample")) EXPECT_TRUE(scenes.count(s["scene_token"].get<std::string>()));
  for (const auto& d : table("sample_data")) {
    EXPECT_TRUE(samples.count(d["sample_token"].get<std::string>()));
    EXPECT_TRUE(poses.count(d["ego_pose_token"].get<std::string>()));
    ASSERT_TRUE(calib.count(d["calibrated_sensor_token"].get<std::string>()));
    for (const char* f : {"filename", "fileformat"}) EXPECT_TRUE(d.at(f).is_string());
    for (const char* f : {"timestamp", "width", "height"}) EXPECT_TRUE(d.at(f).is_number_integer());
    EXPECT_TRUE(d.at("is_key_frame").is_boolean());
  }
  for (const auto& c : table("calibrated_sensor"))
    EXPECT_TRUE(sensors.count(c["sensor_token"].get<std::string>()));
  for (const auto& i : table("instance")) {
    EXPECT_TRUE(categories.count(i["category_token"].get<std::string>()));
    EXPECT_TRUE(annotations.count(i["first_annotation_token"].get<std::string>()));
    EXPECT_TRUE(annotations.count(i["last_annotation_token"].get<std::string>()));
  }
  for (const auto& a : table("sample_annotation")) {
    EXPECT_TRUE(samples.count(a["sample_token"].get<std::string>()));
    EXPECT_TRUE(instances.count(a["instance_token"].get<std::string>()));
    EXPECT_TRUE(visibility.count(a["visibility_token"].get<std::string>()));
    EXPECT_LE(a["attribute_tokens"].size(), 1u);  // the devkit rejects more than one
    for (const auto& t : a["attribute_tokens"]) EXPECT_TRUE(attributes.count(t.get<std::string>()));
    for (const char* f : {"prev", "next"}) {
      const auto t = a[f].get<std::string>();
      EXPECT_TRUE(t.empty() || annotations.count(t));
    }
    EXPECT_EQ(a["translation"].size(), 3u);
    EXPECT_EQ(a["size"].size(), 3u);
    EXPECT_EQ(a["rotation"].size(), 4u);
    EXPECT_TRUE(a["num_lidar_pts"].is_number_integer());
    EXPECT_TRUE(a["num_radar_pts"].is_number_integer());
  }
  std::set<std::string> mapped_logs;
  for (const auto& m : table("map")) {
    ASSERT_TRUE(m.contains("log_tokens"));
    for (const auto& t : m["log_tokens"]) mapped_logs.insert(t.get<std::string>());
    EXPECT_TRUE(std::filesystem::exists(*dir_ / m["filename"].get<std::string>()));
  }
  for (const auto& [token, log] : logs) EXPECT_TRUE(mapped_logs.count(token)) << "log without map " << token;
}

TEST_F(DatabaseTables, SceneChainsAreCompleteAndChronologicalWithJitter) {
  const auto samples = index("sample");
  std::set<std::int64_t> intervals;
  for (const auto& scene : table("scene")) {
    std::string token = scene["first_sample_token"], last;
    std::string prev;
    std::int64_t prev_ts = 0;
    std::size_t n = 0;
    while (!token.empty()) {
      const auto& s = samples.at(token);
      EXPECT_EQ(s["prev"].get<std::string>(), prev);
      EXPECT_EQ(s["scene_token"], scene["token"]);
      const std::int64_t ts = s["timestamp"];
      if (n > 0) {
        EXPECT_GT(ts, prev_ts);
        EXPECT_GT(ts - prev_ts, 380000);
        EXPECT_LT(ts - prev_ts, 620000);
        intervals.insert(ts - prev_ts);
      }
      prev_ts = ts;
      prev = last = token;
      token = s["next"].get<std::string>();
      ++n;
    }
    EXPECT_EQ(last, scene["last_sample_token"].get<std::string>());
    EXPECT_EQ(n, scene["nbr_samples"].get<std::size_t>());
  }
  EXPECT_GT(intervals.size(), 10u) << "key-frame intervals should jitter";
}

TEST_F(DatabaseTables, ScenesAreNamedFromTheValSplitSoTheSplitSelectsThem) {
  const auto val = *io::official_split_scenes("val");
  const std::set<std::string> names(val.begin(), val.end());
  for (const auto& s : table("scene")) EXPECT_TRUE(names.count(s["name"].get<std::string>()));
}

TEST_F(DatabaseTables, EverySampleHasExactlyOneLidarTopKeyFrameWithAnEgoPose) {
  const auto calib = index("calibrated_sensor"), sensors = index("sensor"), poses = index("ego_pose");
  std::map<std::string, int> lidar_per_sample;
  for (const auto& d : table("sample_data")) {
    const auto& sensor =
        sensors.at(calib.at(d["calibrated_sensor_token"].get<std::string>())["sensor_token"]);
    if (d["is_key_frame"] && sensor["channel"] == "LIDAR_TOP") {
      ++lidar_per_sample[d["sample_token"].get<std::string>()];
      EXPECT_EQ(poses.at(d["ego_pose_token"].get<std::string>())["timestamp"], d["timestamp"]);
    }
  }
  for (const auto& s : table("sample")) EXPECT_EQ(lidar_per_sample[s["token"].get<std::string>()], 1);
}

TEST_F(DatabaseTables, InstanceChainsLinkTheirAnnotationsInTime) {
  const auto annotations = index("sample_annotation"), samples = index("sample");
  for (const auto& inst : table("instance")) {
    std::string token = inst["first_annotation_token"], last, prev;
    std::size_t n = 0;
    std::int64_t prev_ts = -1;
    while (!token.empty()) {
      const auto& a = annotations.at(token);
      EXPECT_EQ(a["instance_token"], inst["token"]);
      EXPECT_EQ(a["prev"].get<std::string>(), prev);
      const std::int64_t ts = samples.at(a["sample_token"].get<std::string>())["timestamp"];
      EXPECT_GT(ts, prev_ts);
      prev_ts = ts;
      prev = last = token;
      token = a["next"].get<std::string>();
      ++n;
    }
    EXPECT_EQ(last, inst["last_annotation_token"].get<std::string>());
    EXPECT_EQ(n, inst["nbr_annotations"].get<std::size_t>());
  }
}

TEST_F(DatabaseTables, SomeAnnotatedBoxesHaveNoPointsAndPointsFallWithDistance) {
  const auto samples = index("sample_data");
  std::map<std::string, json> pose_of_sample;
  const auto poses = index("ego_pose");
  for (const auto& d : table("sample_data"))
    pose_of_sample[d["sample_token"]] = poses.at(d["ego_pose_token"].get<std::string>());
  std::size_t zero = 0, near_n = 0, far_n = 0;
  double near_pts = 0, far_pts = 0;
  for (const auto& a : table("sample_annotation")) {
    const int pts = a["num_lidar_pts"].get<int>() + a["num_radar_pts"].get<int>();
    if (pts == 0) ++zero;
    const auto& e = pose_of_sample.at(a["sample_token"])["translation"];
    const double d = std::hypot(a["translation"][0].get<double>() - e[0].get<double>(),
                                a["translation"][1].get<double>() - e[1].get<double>());
    if (d < 15) {
      near_pts += a["num_lidar_pts"].get<int>();
      ++near_n;
    } else if (d > 40) {
      far_pts += a["num_lidar_pts"].get<int>();
      ++far_n;
    }
  }
  EXPECT_GT(zero, 0u);
  EXPECT_LT(zero, table("sample_annotation").size() / 2);
  ASSERT_GT(near_n, 0u);
  ASSERT_GT(far_n, 0u);
  EXPECT_GT(near_pts / near_n, 10 * far_pts / far_n);
}

TEST_F(DatabaseTables, AttributesAndVisibilityVary) {
  const auto attributes = index("attribute");
  std::set<std::string> seen_attributes, seen_visibility;
  for (const auto& a : table("sample_annotation")) {
    for (const auto& t : a["attribute_tokens"])
      seen_attributes.insert(attributes.at(t.get<std::string>())["name"]);
    seen_visibility.insert(a["visibility_token"].get<std::string>());
  }
  for (const char* name : {"vehicle.moving", "vehicle.parked", "vehicle.stopped", "pedestrian.moving",
                           "pedestrian.standing", "cycle.without_rider"}) {
    EXPECT_TRUE(seen_attributes.count(name)) << name;
  }
  EXPECT_EQ(seen_visibility.size(), 4u);
}

TEST_F(DatabaseTables, RotationsAreUnitQuaternionsAboutZ) {
  for (const auto& a : table("sample_annotation")) {
    const auto& q = a["rotation"];
    EXPECT_EQ(q[1].get<double>(), 0.0);
    EXPECT_EQ(q[2].get<double>(), 0.0);
    EXPECT_NEAR(std::hypot(q[0].get<double>(), q[3].get<double>()), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace scoretrack::sim
