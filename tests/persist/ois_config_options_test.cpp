// The association option keys and the presets of the persist config.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scoretrack/core/error.hpp"
#include "scoretrack/persist/ois_config.hpp"

namespace scoretrack::persist {
namespace {

class OisOptionKeys : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("ois_option_keys_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".json");
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string error_of(const std::string& text) {
    try {
      load_ois_config(write(text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path path_;
};

TEST_F(OisOptionKeys, DefaultsAreThePapersRule) {
  const OisConfig c;
  EXPECT_EQ(c.gate_3d, Gate3d::off);
  EXPECT_EQ(c.position_update, PositionUpdate::best_observation);
  EXPECT_FALSE(c.merge_overlapping);
}

TEST_F(OisOptionKeys, EveryOptionIsReadFromTheFile) {
  const OisConfig c = load_ois_config(write(
      R"({"gate_3d": "centre_distance", "gate_3d_min_iou": 0.15, "gate_3d_max_distance": 0.6,
          "position_update": "weighted_mean", "merge_overlapping": true, "merge_min_iou": 0.25,
          "overlap_min_extent": 0.2, "description": "a test"})"));
  EXPECT_EQ(c.gate_3d, Gate3d::centre_distance);
  EXPECT_EQ(c.gate_3d_min_iou, 0.15);
  EXPECT_EQ(c.gate_3d_max_distance, 0.6);
  EXPECT_EQ(c.position_update, PositionUpdate::weighted_mean);
  EXPECT_TRUE(c.merge_overlapping);
  EXPECT_EQ(c.merge_min_iou, 0.25);
  EXPECT_EQ(c.overlap_min_extent, 0.2);
  EXPECT_EQ(load_ois_config(write(R"({"gate_3d": "iou"})")).gate_3d, Gate3d::iou);
}

TEST_F(OisOptionKeys, BadValuesAreConfigErrorsNamingTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"gate_3d": "3d"})", "gate_3d"},
      {R"({"gate_3d": true})", "gate_3d"},
      {R"({"gate_3d_min_iou": 1.0})", "gate_3d_min_iou"},
      {R"({"gate_3d_min_iou": -0.1})", "gate_3d_min_iou"},
      {R"({"gate_3d_max_distance": 0})", "gate_3d_max_distance"},
      {R"({"gate_3d_max_distance": "0.5"})", "gate_3d_max_distance"},
      {R"({"position_update": "mean"})", "position_update"},
      {R"({"merge_overlapping": 1})", "merge_overlapping"},
      {R"({"merge_min_iou": 1.5})", "merge_min_iou"},
      {R"({"overlap_min_extent": -0.1})", "overlap_min_extent"},
      {R"({"preset": "cbmot-score"})", "preset"},
      {R"({"preset": 1})", "preset"},
      {R"({"merge": true})", "merge"},
  };
  for (const auto& [text, key] : cases) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find(std::string("'") + key + "'"), std::string::npos) << text << ": " << e;
  }
}

TEST_F(OisOptionKeys, ShippedPresetFilesEqualTheBuiltInPresets) {
  const std::filesystem::path dir = std::filesystem::path(SCORETRACK_SOURCE_DIR) / "configs";
  for (const char* name : {"ois", "ois-clean"}) {
    const auto preset = ois_preset(name);
    ASSERT_TRUE(preset) << name;
    EXPECT_EQ(ois_config_json(load_ois_config(dir / (std::string(name) + ".json"))), ois_config_json(*preset))
        << name;
    EXPECT_EQ(ois_config_json(load_ois_config_or_preset(name)), ois_config_json(*preset));
  }
  EXPECT_EQ(ois_config_json(*ois_preset("ois")), ois_config_json(OisConfig{}));
  EXPECT_FALSE(ois_preset("ois-unknown"));
}

TEST_F(OisOptionKeys, APresetChangedByKeysAndTheDumpReadsBack) {
  const OisConfig c = load_ois_config(write(R"({"preset": "ois-clean", "merge_overlapping": false})"));
  OisConfig expected = *ois_preset("ois-clean");
  expected.merge_overlapping = false;
  EXPECT_EQ(ois_config_json(c), ois_config_json(expected));
  EXPECT_EQ(ois_config_json(load_ois_config(write(ois_config_json(c)))), ois_config_json(c));
}

}  // namespace
}  // namespace scoretrack::persist
