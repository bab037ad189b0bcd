// simulate --ois: the noise knobs, and the default output that must not move by a byte.
#include "scoretrack/persist/ois_simulation.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scoretrack/core/error.hpp"
#include "scoretrack/persist/ois_input.hpp"

namespace scoretrack::persist {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return h;
}

class OisSimulation : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ois_simulation_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// The digests of seed 1's files as written before the knobs existed (commit f1fb190).
TEST_F(OisSimulation, DefaultOutputIsUnchangedByTheKnobs) {
  simulate_ois(dir_ / "a", 1);
  const std::string frames = slurp(dir_ / "a" / "ois_frames.json");
  const std::string truth = slurp(dir_ / "a" / "ois_ground_truth.json");
  EXPECT_EQ(frames.size(), 496126u);
  EXPECT_EQ(fnv1a(frames), 0x57112c5195c37314ull);
  EXPECT_EQ(truth.size(), 92879u);
  EXPECT_EQ(fnv1a(truth), 0xbd8d8fc62ba8690eull);
  // Explicit default knobs are the defaults.
  simulate_ois(dir_ / "b", 1, {1.0, 0.002});
  EXPECT_EQ(slurp(dir_ / "b" / "ois_frames.json"), frames);
}

TEST_F(OisSimulation, KnobsChangeCentroidsAndPosesButNotTheTruth) {
  simulate_ois(dir_ / "a", 3);
  simulate_ois(dir_ / "noise", 3, {3.0, 0.002});
  simulate_ois(dir_ / "drift", 3, {1.0, 0.01});
  const auto base = read_ois_input(dir_ / "a" / "ois_frames.json");
  const auto noisy = read_ois_input(dir_ / "noise" / "ois_frames.json");
  const auto drifted = read_ois_input(dir_ / "drift" / "ois_frames.json");
  // The same random draws: same detections (labels, boxes) and ground truth, centroids and poses moved.
  EXPECT_EQ(slurp(dir_ / "a" / "ois_ground_truth.json"), slurp(dir_ / "noise" / "ois_ground_truth.json"));
  EXPECT_EQ(slurp(dir_ / "a" / "ois_ground_truth.json"), slurp(dir_ / "drift" / "ois_ground_truth.json"));
  // The noise draws are the same, scaled: noisy - base = 2 (base - truth) for every detection of an object.
  double moved = 0, drift_more = 0;
  std::size_t detections = 0, changed = 0;
  for (std::size_t s = 0; s < base.size(); ++s) {
    const auto& fb = base[s].frames;
    for (std::size_t f = 0; f < fb.size(); ++f) {
      ASSERT_EQ(noisy[s].frames[f].detections.size(), fb[f].detections.size());
      ASSERT_EQ(drifted[s].frames[f].detections.size(), fb[f].detections.size());
      EXPECT_EQ(noisy[s].frames[f].world_from_camera.matrix(), fb[f].world_from_camera.matrix());
      for (std::size_t d = 0; d < fb[f].detections.size(); ++d) {
        EXPECT_EQ(noisy[s].frames[f].detections[d].label, fb[f].detections[d].label);
        EXPECT_EQ(drifted[s].frames[f].detections[d].centroid, fb[f].detections[d].centroid);
        const double delta =
            (noisy[s].frames[f].detections[d].centroid - fb[f].detections[d].centroid).norm();
        moved += delta;
        changed += delta > 0.0;
        ++detections;
      }
    }
    drift_more +=
        (drifted[s].frames.back().world_from_camera.translation() - fb.back().world_from_camera.translation())
            .norm();
  }
  ASSERT_GT(detections, 500u);
  EXPECT_GT(changed, detections * 9 / 10);  // all but the false positives
  EXPECT_GT(moved / double(detections), 0.02);
  EXPECT_LT(moved / double(detections), 0.5);
  EXPECT_GT(drift_more, 0.0);
}

TEST_F(OisSimulation, KnobsOutOfRangeAreConfigErrors) {
  EXPECT_THROW(simulate_ois(dir_, 1, {-1.0, 0.002}), ConfigError);
  EXPECT_THROW(simulate_ois(dir_, 1, {1.0, 2.0}), ConfigError);
  EXPECT_FALSE(fs::exists(dir_ / "ois_frames.json"));
}

}  // namespace
}  // namespace scoretrack::persist
