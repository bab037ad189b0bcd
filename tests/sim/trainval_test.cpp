// simulate --trainval: the full sensor set of the car in the tables, detections only for val scenes, and
// the ordinary outputs untouched by it.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scoretrack/io/splits.hpp"
#include "scoretrack/sim/simulate.hpp"
#include "sim_test_support.hpp"

namespace scoretrack::sim {
namespace {

using testing::fresh_dir;
using testing::read_bytes;
using testing::read_json;

const std::filesystem::path kSamples = std::filesystem::path(SCORETRACK_SOURCE_DIR) / "data_samples";

SimulateOptions trainval_options(const std::filesystem::path& out) {
  SimulateOptions o;
  o.out_dir = out;
  o.trainval = true;
  o.scenes = 14;  // scene-0001 .. scene-0016 in name order: train and val scenes
  o.seed = 3;
  o.samples_per_scene = 12;
  o.boxes_per_sample = 60;
  return o;
}

class Trainval : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(fresh_dir("trainval"));
    summary_ = simulate(trainval_options(*dir_));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static nlohmann::json table(const std::string& name) {
    return read_json(*dir_ / "v1.0-trainval" / (name + ".json"));
  }
  static std::filesystem::path* dir_;
  static SimulateSummary summary_;
};
std::filesystem::path* Trainval::dir_ = nullptr;
SimulateSummary Trainval::summary_;

TEST(TrainvalOutputs, TheOrdinaryOutputsAreUnchanged) {
  // data_samples/ was written by the command in data_samples/README.md before --trainval existed; a
  // --trainval run next to it must not change what that command writes, byte for byte.
  const auto dir = fresh_dir("unchanged");
  simulate(trainval_options(dir / "tv"));
  SimulateOptions o;
  o.out_dir = dir / "plain";
  o.scenes = 4;
  o.seed = 2028;
  o.samples_per_scene = 40;
  o.boxes_per_sample = 50;
  simulate(o);
  for (const auto& e : std::filesystem::directory_iterator(kSamples / "v1.0-trainval")) {
    const auto name = e.path().filename();
    EXPECT_EQ(read_bytes(dir / "plain" / "v1.0-trainval" / name), read_bytes(e.path())) << name;
  }
  EXPECT_EQ(read_bytes(dir / "plain" / "frames_meta.json"), read_bytes(kSamples / "frames_meta.json"));
  std::filesystem::remove_all(dir);
}

TEST_F(Trainval, ScenesComeFromTrainAndValInNameOrder) {
  const auto scenes = table("scene");
  ASSERT_EQ(scenes.size(), 14u);
  const auto val = *io::official_split_scenes("val");
  const std::set<std::string> val_names(val.begin(), val.end());
  std::size_t in_val = 0;
  std::string previous;
  for (const auto& s : scenes) {
    const auto name = s["name"].get<std::string>();
    EXPECT_LT(previous, name);
    previous = name;
    in_val += val_names.count(name);
  }
  EXPECT_GT(in_val, 0u);
  EXPECT_LT(in_val, 14u);
  EXPECT_EQ(summary_.detected_scenes, in_val);
}

TEST_F(Trainval, LogsHoldEightToSeventeenConsecutiveScenes) {
  // nuScenes: 850 scenes in 68 logs. Only the log of the last scene written may be cut short.
  const auto scenes = table("scene");
  std::vector<std::pair<std::string, std::size_t>> runs;  // (log, consecutive scenes)
  for (const auto& s : scenes) {
    const std::string log = s["log_token"];
    if (runs.empty() || runs.back().first != log)
      runs.emplace_back(log, 1);
    else
      ++runs.back().second;
  }
  std::set<std::string> logs;
  for (const auto& l : table("log")) logs.insert(l["token"]);
  EXPECT_EQ(logs.size(), runs.size());  // each log's scenes are consecutive
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_TRUE(logs.count(runs[i].first));
    EXPECT_LE(runs[i].second, 17u);
    if (i + 1 < runs.size()) {
      EXPECT_GE(runs[i].second, 8u);
    }
  }
}

TEST_F(Trainval, EverySensorHasACalibrationPerSceneAndAKeyFramePerSample) {
  const auto sensors = table("sensor");
  std::map<std::string, std::string> channel;
  for (const auto& s : sensors) channel[s["token"]] = s["channel"];
  const auto calibrations = table("calibrated_sensor");
  EXPECT_EQ(calibrations.size(), 14u * 12u);
  std::map<std::string, std::string> channel_of_calibration;
  for (const auto& c : calibrations) {
    const std::string ch = channel.at(c["sensor_token"]);
    channel_of_calibration[c["token"]] = ch;
    EXPECT_EQ(c["camera_intrinsic"].size(), ch.starts_with("CAM") ? 3u : 0u) << ch;
  }
  std::map<std::string, std::int64_t> sample_time;
  for (const auto& s : table("sample")) sample_time[s["token"]] = s["timestamp"];
  std::set<std::string> poses;
  for (const auto& p : table("ego_pose")) poses.insert(p["token"]);
  const auto data = table("sample_data");
  EXPECT_EQ(poses.size(), data.size());
  std::map<std::pair<std::string, std::string>, int> key_frames;  // (sample, channel)
  std::map<std::string, std::size_t> per_channel;
  for (const auto& d : data) {
    const std::string ch = channel_of_calibration.at(d["calibrated_sensor_token"]);
    ++per_channel[ch];
    ASSERT_TRUE(sample_time.count(d["sample_token"]));
    EXPECT_TRUE(poses.count(d["ego_pose_token"]));
    if (!d["is_key_frame"].get<bool>()) {
      EXPECT_TRUE(d["filename"].get<std::string>().starts_with("sweeps/" + ch + "/"));
      continue;
    }
    ++key_frames[{d["sample_token"], ch}];
    EXPECT_TRUE(d["filename"].get<std::string>().starts_with("samples/" + ch + "/"));
    const std::int64_t dt = d["timestamp"].get<std::int64_t>() - sample_time.at(d["sample_token"]);
    if (ch == "LIDAR_TOP")
      EXPECT_EQ(dt, 0);  // the sample's time is its lidar key frame's
    else
      EXPECT_LT(std::llabs(dt), 60000) << ch;  // within half a camera / radar period
  }
  EXPECT_EQ(key_frames.size(), sample_time.size() * 12);
  for (const auto& [k, n] : key_frames) EXPECT_EQ(n, 1) << k.first << " " << k.second;
  // Rates: per scene of 12 key frames (5.5 s) about 20 Hz lidar, 12 Hz cameras, 13 Hz radars.
  const double seconds = 14 * 5.5;
  EXPECT_NEAR(per_channel["LIDAR_TOP"] / seconds, 20.0, 1.5);
  EXPECT_NEAR(per_channel["CAM_FRONT"] / seconds, 12.0, 1.5);
  EXPECT_NEAR(per_channel["RADAR_FRONT"] / seconds, 13.0, 1.5);
}

TEST_F(Trainval, SampleDataChainsRunInTimeOrderPerSensor) {
  const auto data = table("sample_data");
  std::map<std::string, const nlohmann::json*> by_token;
  for (const auto& d : data) by_token[d["token"]] = &d;
  std::size_t heads = 0, visited = 0;
  for (const auto& d : data) {
    if (!d["prev"].get<std::string>().empty()) continue;
    ++heads;
    const nlohmann::json* cur = &d;
    while (true) {
      ++visited;
      const std::string next = (*cur)["next"];
      if (next.empty()) break;
      const nlohmann::json* n = by_token.at(next);
      EXPECT_EQ((*n)["prev"], (*cur)["token"]);
      EXPECT_EQ((*n)["calibrated_sensor_token"], (*cur)["calibrated_sensor_token"]);
      EXPECT_GT((*n)["timestamp"].get<std::int64_t>(), (*cur)["timestamp"].get<std::int64_t>());
      cur = n;
    }
  }
  EXPECT_EQ(heads, 14u * 12u);  // one chain per sensor and scene
  EXPECT_EQ(visited, data.size());
}

TEST_F(Trainval, DetectionsAndFramesCoverExactlyTheValScenes) {
  const auto val = *io::official_split_scenes("val");
  const std::set<std::string> val_names(val.begin(), val.end());
  std::set<std::string> val_scene_tokens;
  for (const auto& s : table("scene"))
    if (val_names.count(s["name"])) val_scene_tokens.insert(s["token"]);
  std::set<std::string> val_samples;
  for (const auto& s : table("sample"))
    if (val_scene_tokens.count(s["scene_token"])) val_samples.insert(s["token"]);
  const auto det = read_json(*dir_ / "detections.json");
  std::set<std::string> detected;
  for (const auto& [token, boxes] : det["results"].items()) detected.insert(token);
  EXPECT_EQ(detected, val_samples);
  std::set<std::string> framed;
  const auto frames = read_json(*dir_ / "frames_meta.json");
  for (const auto& f : frames["frames"]) framed.insert(f["token"]);
  EXPECT_EQ(framed, val_samples);
}

}  // namespace
}  // namespace scoretrack::sim
