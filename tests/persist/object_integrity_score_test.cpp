#include "scoretrack/persist/object_integrity_score.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scoretrack/core/error.hpp"
#include "scoretrack/persist/ois_config.hpp"

namespace scoretrack::persist {
namespace {

TEST(ObjectIntegrityScore, DepthScoreIsLinearBetweenTheReliableRanges) {
  const OisConfig c;  // d_min 0.8, d_max 3.0
  EXPECT_DOUBLE_EQ(depth_score(0.8, c), 0.0);
  EXPECT_DOUBLE_EQ(depth_score(3.0, c), 1.0);
  EXPECT_NEAR(depth_score(1.9, c), 0.5, 1e-12);
  EXPECT_NEAR(depth_score(1.35, c), 0.25, 1e-12);
}

TEST(ObjectIntegrityScore, DepthScoreIsClippedOutsideTheReliableRanges) {
  const OisConfig c;
  EXPECT_EQ(depth_score(0.3, c), 0.0);
  EXPECT_EQ(depth_score(0.0, c), 0.0);
  EXPECT_EQ(depth_score(3.5, c), 1.0);
  EXPECT_EQ(depth_score(100.0, c), 1.0);
}

TEST(ObjectIntegrityScore, ObjectScoreWeighsClassProbabilityAndDepth) {
  const OisConfig c;  // a = 0.4
  EXPECT_NEAR(object_integrity_score(0.9, 1.9, c), 0.4 * 0.9 + 0.6 * 0.5, 1e-12);
  EXPECT_NEAR(object_integrity_score(0.5, 3.0, c), 0.8, 1e-12);
  EXPECT_NEAR(object_integrity_score(1.0, 0.5, c), 0.4, 1e-12);
  OisConfig only_poc = c;
  only_poc.poc_weight = 1.0;
  EXPECT_DOUBLE_EQ(object_integrity_score(0.37, 2.0, only_poc), 0.37);
  OisConfig custom = c;
  custom.d_min = 1.0, custom.d_max = 2.0, custom.poc_weight = 0.5;
  EXPECT_NEAR(object_integrity_score(0.6, 1.5, custom), 0.5 * 0.6 + 0.5 * 0.5, 1e-12);
}

class OisConfigFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("ois_config_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".json");
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

TEST_F(OisConfigFile, ShippedConfigHoldsTheDefaults) {
  const OisConfig c = load_ois_config(std::filesystem::path(SCORETRACK_SOURCE_DIR) / "configs/ois.json");
  const OisConfig d;
  EXPECT_EQ(c.d_min, d.d_min);
  EXPECT_EQ(c.d_max, d.d_max);
  EXPECT_EQ(c.poc_weight, d.poc_weight);
  EXPECT_EQ(c.k_nearest, d.k_nearest);
  EXPECT_EQ(c.iou_threshold, d.iou_threshold);
  EXPECT_EQ(c.near_plane, d.near_plane);
  EXPECT_EQ(c.grid_cell_size, d.grid_cell_size);
}

TEST_F(OisConfigFile, PartialConfigKeepsDefaultsForMissingKeys) {
  const OisConfig c = load_ois_config(write(R"({"k_nearest": 8, "poc_weight": 0.25})"));
  EXPECT_EQ(c.k_nearest, 8u);
  EXPECT_EQ(c.poc_weight, 0.25);
  EXPECT_EQ(c.d_max, 3.0);
}

TEST_F(OisConfigFile, UnknownKeyIsAConfigErrorNamingTheKey) {
  try {
    load_ois_config(write(R"({"d_min": 0.8, "dmax": 3.0})"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'dmax'"), std::string::npos) << e.what();
  }
}

TEST_F(OisConfigFile, OutOfRangeValuesAreConfigErrors) {
  EXPECT_THROW(load_ois_config(write(R"({"poc_weight": 1.5})")), ConfigError);
  EXPECT_THROW(load_ois_config(write(R"({"d_min": 3.0, "d_max": 2.0})")), ConfigError);
  EXPECT_THROW(load_ois_config(write(R"({"iou_threshold": 1.0})")), ConfigError);
  EXPECT_THROW(load_ois_config(write(R"({"k_nearest": 0})")), ConfigError);
  EXPECT_THROW(load_ois_config(write(R"({"k_nearest": 2.5})")), ConfigError);
  EXPECT_THROW(load_ois_config(write(R"({"near_plane": -1})")), ConfigError);
  EXPECT_THROW(load_ois_config(write(R"({"grid_cell_size": 0})")), ConfigError);
  EXPECT_THROW(load_ois_config(write(R"({"d_min": "0.8"})")), ConfigError);
  EXPECT_THROW(load_ois_config(write(R"([1, 2])")), ConfigError);
  EXPECT_THROW(load_ois_config(write(R"({"d_min": )")), ConfigError);
}

}  // namespace
}  // namespace scoretrack::persist
