#include "scoretrack/tracking/tracker_config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"

namespace scoretrack::tracking {
namespace {

const std::string kConfigs = std::string(SCORETRACK_SOURCE_DIR) + "/configs/";

TEST(TrackerConfig, ShippedPresetFilesEqualTheBuiltInPresets) {
  for (const char* name : {"centerpoint", "cbmot-count", "cbmot-score"}) {
    const auto from_file = load_config_file(kConfigs + name + ".json");
    EXPECT_EQ(to_json(from_file), to_json(*preset(name))) << name;
  }
}

TEST(TrackerConfig, PresetsCarryTheReferenceParameters) {
  const auto cp = *preset("centerpoint");
  EXPECT_EQ(cp.max_age, 3);
  EXPECT_DOUBLE_EQ(cp.max_distance[class_index(ObjectClass::motorcycle)], 13);
  EXPECT_FALSE(cp.tracked_classes.contains(ObjectClass::barrier));
  const auto cs = *preset("cbmot-score");
  EXPECT_EQ(cs.lifecycle, Lifecycle::score);
  EXPECT_DOUBLE_EQ(cs.decay, 0.2);
  EXPECT_EQ(cs.max_age, 40);
  EXPECT_TRUE(cs.tracked_classes.contains(ObjectClass::barrier));
  EXPECT_FALSE(cs.output_classes.contains(ObjectClass::barrier));
  EXPECT_DOUBLE_EQ(cs.max_distance[class_index(ObjectClass::car)], 3);
}

TEST(TrackerConfig, UnknownKeysAndBadValuesAreErrorsNamingTheKey) {
  const auto bad = [](const char* text) {
    try {
      apply_config_json({}, nlohmann::json::parse(text), "cfg.json");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(bad(R"({"decayy": 0.1})").find("decayy"), std::string::npos);
  EXPECT_NE(bad(R"({"decay": "x"})").find("decay"), std::string::npos);
  EXPECT_NE(bad(R"({"decay": 1.5})").find("decay"), std::string::npos);
  EXPECT_NE(bad(R"({"max_distance": {"plane": 2}})").find("plane"), std::string::npos);
  EXPECT_NE(bad(R"({"score_update": "nn"})").find("score_update"), std::string::npos);
  EXPECT_NE(bad(R"({"max_age": 0})").find("max_age"), std::string::npos);
  EXPECT_NE(bad(R"({"output_classes": ["barrier"]})").find("barrier"), std::string::npos);
}

TEST(TrackerConfig, SetParameterOverridesOneValue) {
  auto c = *preset("cbmot-score");
  set_parameter(c, "decay", "0.15");
  set_parameter(c, "max_distance.car", "2.5");
  set_parameter(c, "score_update", "parallel");
  set_parameter(c, "activation_threshold", "none");
  set_parameter(c, "max_age", "10");
  EXPECT_DOUBLE_EQ(c.decay, 0.15);
  EXPECT_DOUBLE_EQ(c.max_distance[class_index(ObjectClass::car)], 2.5);
  EXPECT_EQ(c.score_update, ScoreUpdate::parallel_addition);
  EXPECT_FALSE(c.activation_threshold.has_value());
  EXPECT_EQ(c.max_age, 10);
  EXPECT_THROW(set_parameter(c, "nonsense", "1"), ConfigError);
}

TEST(TrackerConfig, PresetKeyIsAppliedFirstThenOverridden) {
  const auto c =
      apply_config_json({}, nlohmann::json::parse(R"({"preset": "cbmot-score", "decay": 0.1})"), "x");
  EXPECT_EQ(c.max_age, 40);
  EXPECT_DOUBLE_EQ(c.decay, 0.1);
}

}  // namespace
}  // namespace scoretrack::tracking
