#pragma once
// Writes tiny nuScenes table sets (and tracking submissions) into a temporary folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

namespace scoretrack::eval::testing {

using nlohmann::json;

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("scoretrack-eval-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_json(const std::filesystem::path& p, const json& j) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << j.dump();
}

inline std::string tok(const std::string& kind, int i) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%027d", kind.substr(0, 5).c_str(), i);
  return buf;
}

struct FakeAnn {
  std::string instance;  // instance token
  int frame;
  std::array<double, 3> translation;
  std::array<double, 3> size = {1.8, 4.5, 1.6};
  int lidar = 10, radar = 0;
};

// One database version folder with one or more scenes; key frames 0.5 s apart, identity rotations.
struct FakeDb {
  struct Scene {
    std::string name;
    int frames;
    std::vector<std::array<double, 3>> ego;  // per frame
  };
  std::vector<Scene> scenes;
  std::vector<std::pair<std::string, std::string>> instances;  // token, category name
  std::vector<FakeAnn> anns;                                   // frame index relative to its scene
  std::vector<int> ann_scene;                                  // scene index per annotation
  json splits = json::object();

  std::string sample_token(int scene, int frame) const { return tok("sampl", scene * 1000 + frame); }

  void write(const std::filesystem::path& version_dir) const {
    json scene = json::array(), sample = json::array(), sample_data = json::array(), ego_pose = json::array();
    json categories = json::array(), instance = json::array(), annotation = json::array();
    const json sensor =
        json::array({{{"token", tok("senso", 1)}, {"channel", "LIDAR_TOP"}, {"modality", "lidar"}},
                     {{"token", tok("senso", 2)}, {"channel", "CAM_FRONT"}, {"modality", "camera"}}});
    const json calibrated = json::array({{{"token", tok("calib", 1)}, {"sensor_token", tok("senso", 1)}},
                                         {{"token", tok("calib", 2)}, {"sensor_token", tok("senso", 2)}}});
    int sd = 0;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      const int n = scenes[s].frames;
      scene.push_back({{"token", tok("scene", int(s))},
                       {"name", scenes[s].name},
                       {"log_token", tok("log", 0)},
                       {"nbr_samples", n},
                       {"first_sample_token", sample_token(int(s), 0)},
                       {"last_sample_token", sample_token(int(s), n - 1)},
                       {"description", ""}});
      for (int f = 0; f < n; ++f) {
        const std::int64_t ts = 1'000'000 + 500'000LL * f + 100'000'000LL * std::int64_t(s);
        sample.push_back({{"token", sample_token(int(s), f)},
                          {"timestamp", ts},
                          {"scene_token", tok("scene", int(s))},
                          {"prev", f ? sample_token(int(s), f - 1) : ""},
                          {"next", f + 1 < n ? sample_token(int(s), f + 1) : ""}});
        // A camera key frame too, and a non-key lidar sweep, which must both be ignored.
        for (int k = 0; k < 3; ++k) {
          const bool lidar = k != 1;
          const bool key = k != 2;
          const auto pose = k == 0 ? scenes[s].ego[f] : std::array<double, 3>{9999, 9999, 0};
          sample_data.push_back({{"token", tok("sdata", sd)},
                                 {"sample_token", sample_token(int(s), f)},
                                 {"ego_pose_token", tok("egopo", sd)},
                                 {"calibrated_sensor_token", lidar ? tok("calib", 1) : tok("calib", 2)},
                                 {"timestamp", ts},
                                 {"fileformat", "pcd"},
                                 {"is_key_frame", key},
                                 {"height", 0},
                                 {"width", 0},
                                 {"filename", "x"},
                                 {"prev", ""},
                                 {"next", ""}});
          ego_pose.push_back({{"token", tok("egopo", sd)},
                              {"timestamp", ts},
                              {"rotation", {1, 0, 0, 0}},
                              {"translation", pose}});
          ++sd;
        }
      }
    }
    std::map<std::string, std::string> cat_tokens;
    for (const auto& [inst, cat] : instances) {
      if (!cat_tokens.count(cat)) {
        cat_tokens[cat] = tok("categ", int(cat_tokens.size()));
        categories.push_back({{"token", cat_tokens[cat]}, {"name", cat}, {"description", ""}});
      }
      instance.push_back({{"token", inst},
                          {"category_token", cat_tokens[cat]},
                          {"nbr_annotations", 0},
                          {"first_annotation_token", ""},
                          {"last_annotation_token", ""}});
    }
    for (std::size_t a = 0; a < anns.size(); ++a) {
      const auto& an = anns[a];
      annotation.push_back({{"token", tok("annot", int(a))},
                            {"sample_token", sample_token(ann_scene[a], an.frame)},
                            {"instance_token", an.instance},
                            {"visibility_token", "4"},
                            {"attribute_tokens", json::array()},
                            {"translation", an.translation},
                            {"size", an.size},
                            {"rotation", {1, 0, 0, 0}},
                            {"prev", ""},
                            {"next", ""},
                            {"num_lidar_pts", an.lidar},
                            {"num_radar_pts", an.radar}});
    }
    write_json(version_dir / "scene.json", scene);
    write_json(version_dir / "sample.json", sample);
    write_json(version_dir / "sample_data.json", sample_data);
    write_json(version_dir / "ego_pose.json", ego_pose);
    write_json(version_dir / "sensor.json", sensor);
    write_json(version_dir / "calibrated_sensor.json", calibrated);
    write_json(version_dir / "category.json", categories);
    write_json(version_dir / "instance.json", instance);
    write_json(version_dir / "sample_annotation.json", annotation);
    if (!splits.empty()) write_json(version_dir / "splits.json", splits);
  }
};

// eval.md 15.6: scene-9001 as the custom split "mysplit" of a fake v1.0-mini.
inline FakeDb synthetic_database() {
  FakeDb db;
  FakeDb::Scene s{"scene-9001", 6, {}};
  for (int k = 0; k < 6; ++k) s.ego.push_back({100.0 + 5 * k, 200, 0});
  db.scenes.push_back(s);
  db.splits["mysplit"] = {"scene-9001"};
  const std::string I1 = tok("insta", 1), I2 = tok("insta", 2), I3 = tok("insta", 3), R = tok("insta", 4),
                    I4 = tok("insta", 5), I5 = tok("insta", 6), I6 = tok("insta", 7);
  db.instances = {{I1, "vehicle.car"},     {I2, "vehicle.car"},
                  {I3, "vehicle.bicycle"}, {R, "static_object.bicycle_rack"},
                  {I4, "vehicle.bicycle"}, {I5, "human.pedestrian.child"},
                  {I6, "animal"}};
  for (int k = 0; k < 6; ++k) {
    db.anns.push_back({I1, k, {110.0 + 5 * k, 203, 0.8}, {1.8, 4.5, 1.6}, k == 2 ? 0 : 10, 0});
    db.anns.push_back({I2, k, {155.0 + 5 * k, 200, 0.8}, {1.8, 4.5, 1.6}, 10, 0});
    db.anns.push_back({I3, k, {120, 190, 0.5}, {0.6, 1.7, 1.2}, 5, 0});
    db.anns.push_back({R, k, {120, 190, 0.5}, {2, 3, 1.5}, 0, 0});
    if (k <= 3) db.anns.push_back({I4, k, {125, 195, 0.5}, {0.6, 1.7, 1.2}, 3, 0});
    db.anns.push_back({I5, k, {105.0 + 5 * k, 201, 0.9}, {0.6, 0.6, 1.7}, k == 4 ? 0 : 2, k == 4 ? 1 : 0});
    if (k == 0) db.anns.push_back({I6, k, {130, 200, 0.3}, {0.5, 0.5, 0.5}, 4, 0});
  }
  db.ann_scene.assign(db.anns.size(), 0);
  return db;
}

inline json track_box(const std::string& sample, std::array<double, 3> t, const std::string& id,
                      const std::string& name, double score) {
  return {{"sample_token", sample}, {"translation", t},  {"size", {1, 1, 1}},     {"rotation", {1, 0, 0, 0}},
          {"velocity", {0, 0}},     {"tracking_id", id}, {"tracking_name", name}, {"tracking_score", score}};
}

inline json meta() {
  return {{"use_camera", false},
          {"use_lidar", true},
          {"use_radar", false},
          {"use_map", false},
          {"use_external", false}};
}

// The predictions of 15.6.
inline json synthetic_submission(const FakeDb& db) {
  json results = json::object();
  for (int k = 0; k < 6; ++k) {
    const std::string s = db.sample_token(0, k);
    json boxes = json::array();
    if (k != 3) boxes.push_back(track_box(s, {110.3 + 5 * k, 203, 0.8}, "c1", "car", 0.8));
    if (k <= 1) boxes.push_back(track_box(s, {108.0 + 5 * k, 215, 0.8}, "c2", "car", 0.3));
    boxes.push_back(track_box(s, {160.0 + 5 * k, 200, 0.8}, "c3", "car", 0.9));
    boxes.push_back(track_box(s, {120.2, 190.1, 0.5}, "b1", "bicycle", 0.7));
    if (k <= 3) boxes.push_back(track_box(s, {125.1, 195, 0.5}, "b2", "bicycle", 0.6));
    boxes.push_back(track_box(s, {105.2 + 5 * k, 201, 0.9}, k <= 2 ? "p1" : "p2", "pedestrian", 0.9));
    boxes.push_back(track_box(s, {115.0 + 5 * k, 190, 0.5}, "t1", "truck", 0.5));
    results[s] = boxes;
  }
  return {{"meta", meta()}, {"results", results}};
}

}  // namespace scoretrack::eval::testing
