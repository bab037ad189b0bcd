// simulate --detector / --detector-model: the profiles change the detections as documented, the default
// changes nothing, and bad model files are refused naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../e2e/cli.hpp"
#include "../io/test_files.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/sim/detector_profile.hpp"

namespace {

namespace fs = std::filesystem;
using scoretrack::testing::run;
using scoretrack::testing::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json simulate(const TempDir& dir, const std::string& name, const std::string& flags) {
  const auto out = dir.path() / name;
  const auto r = run("simulate --out " + out.string() + " --scenes 2 --seed 4 --samples-per-scene 8 " +
                     "--boxes-per-sample 80 " + flags);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(slurp(out / "detections.json"));
}

TEST(DetectorProfiles, TheDefaultProfileIsTheCalibratedModelByteForByte) {
  TempDir dir;
  simulate(dir, "a", "");
  simulate(dir, "b", "--detector centerpoint");
  EXPECT_EQ(slurp(dir.path() / "a" / "detections.json"), slurp(dir.path() / "b" / "detections.json"));
}

TEST(DetectorProfiles, ThresholdedKeepsOnlyConfidentBoxesAndCameraLosesVelocities) {
  TempDir dir;
  const auto base = simulate(dir, "base", "");
  const auto thresholded = simulate(dir, "thr", "--detector thresholded");
  const auto camera = simulate(dir, "cam", "--detector camera");
  std::size_t n_base = 0, n_thr = 0, zero_base = 0, zero_cam = 0, n_cam = 0;
  for (const auto& [token, boxes] : base["results"].items()) {
    n_base += boxes.size();
    for (const auto& b : boxes) zero_base += b["velocity"][0] == 0.0 && b["velocity"][1] == 0.0;
  }
  for (const auto& [token, boxes] : thresholded["results"].items()) {
    for (const auto& b : boxes) EXPECT_GE(b["detection_score"].get<double>(), 0.6);
    n_thr += boxes.size();
  }
  for (const auto& [token, boxes] : camera["results"].items()) {
    n_cam += boxes.size();
    for (const auto& b : boxes) zero_cam += b["velocity"][0] == 0.0 && b["velocity"][1] == 0.0;
  }
  EXPECT_GT(n_thr, 0u);
  EXPECT_LT(n_thr * 3, n_base);
  EXPECT_GT(n_cam, 0u);
  EXPECT_GT(zero_cam, zero_base + n_cam / 20);  // 30 % of the true positives' velocities are missing
}

TEST(DetectorProfiles, AModelFileOverridesFieldsAndRefusesUnknownKeys) {
  TempDir dir;
  const auto model = dir.write("model.json", R"({"profile": "thresholded", "min_output_score": 0.8})");
  const auto j = simulate(dir, "m", "--detector-model " + model.string());
  for (const auto& [token, boxes] : j["results"].items()) {
    for (const auto& b : boxes) EXPECT_GE(b["detection_score"].get<double>(), 0.8);
  }
  const auto bad = dir.write("bad.json", R"({"per_class": {"car": {"max_recal": 0.5}}})");
  const auto r =
      run("simulate --out " + (dir.path() / "x").string() + " --scenes 1 --detector-model " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("\"per_class\".car.max_recal: unknown key"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "x"));
  const auto unknown = run("simulate --out " + (dir.path() / "y").string() + " --scenes 1 --detector lidar2");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("known: centerpoint, noisy, thresholded, camera"), std::string::npos)
      << unknown.output;
}

TEST(DetectorProfiles, NoisyDoublesThePositionAndVelocityErrorOfTheModel) {
  const auto base = scoretrack::sim::model_params(scoretrack::sim::Difficulty::nuscenes).detector;
  const auto noisy = scoretrack::sim::apply_detector_profile(base, "noisy");
  EXPECT_EQ(noisy.position_error_scale, 2.0);
  EXPECT_EQ(noisy.velocity_error_scale, 2.0);
  EXPECT_EQ(noisy.noise_scale, base.noise_scale);  // size and yaw errors unchanged
  EXPECT_THROW(scoretrack::sim::apply_detector_profile(base, "x"), scoretrack::ConfigError);
}

}  // namespace
