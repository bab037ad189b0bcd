#include "scoretrack/tracking/tracker_config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"

namespace scoretrack::tracking {
namespace {

const std::string kConfigs = std::string(SCORETRACK_SOURCE_DIR) + "/configs/";

TEST(TrackerConfig, ShippedPresetFilesEqualTheBuiltInPresets) {
  for (const char* name : {"centerpoint", "cbmot-count", "cbmot-score", "cbmot-learned-fusion"}) {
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
  EXPECT_NE(bad(R"({"preset": "cbmot-score", "decay": 1.5})").find("decay must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(bad(R"({"max_distance": {"plane": 2}})").find("plane"), std::string::npos);
  EXPECT_NE(bad(R"({"score_update": "neural"})").find("score_update"), std::string::npos);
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

TEST(TrackerConfig, PerClassEntriesOverlayTheSharedParametersAndRoundTrip) {
  const auto j = nlohmann::json::parse(R"({"preset": "cbmot-score", "decay": 0.1,
      "per_class": {"car": {"decay": 0.3, "max_distance": {"car": 2.5}}, "bus": {}}})");
  const auto c = apply_config_json({}, j, "test");
  ASSERT_EQ(c.per_class.size(), 2u);
  const auto& bus = c.per_class[0].cls == ObjectClass::bus ? c.per_class[0] : c.per_class[1];
  const auto& car = c.per_class[0].cls == ObjectClass::car ? c.per_class[0] : c.per_class[1];
  EXPECT_EQ(car.config.decay, 0.3);
  EXPECT_EQ(car.config.max_distance[class_index(ObjectClass::car)], 2.5);
  EXPECT_EQ(car.config.score_update, ScoreUpdate::multiplication);  // shared
  EXPECT_EQ(bus.config.decay, 0.1);                                 // shared, applied before per_class
  EXPECT_TRUE(car.config.tracked_classes.contains(ObjectClass::car));
  EXPECT_FALSE(car.config.tracked_classes.contains(ObjectClass::bus));
  // Printed as differences only, and read back to the same config.
  const auto printed = to_json(c);
  EXPECT_EQ(printed["per_class"]["car"],
            nlohmann::json::parse(R"({"decay": 0.3, "max_distance": {"car": 2.5}})"));
  EXPECT_EQ(printed["per_class"]["bus"], nlohmann::json::object());
  EXPECT_EQ(to_json(apply_config_json({}, printed, "again")), printed);
}

TEST(TrackerConfig, SharedParametersSetLaterApplyToEveryClassOfItsOwn) {
  auto c = apply_config_json(
      {}, nlohmann::json::parse(R"({"preset": "cbmot-score", "per_class": {"car": {"decay": 0.3}}})"),
      "test");
  set_parameter(c, "score_update", "max");
  set_parameter(c, "decay", "0.05");
  ASSERT_EQ(c.per_class.size(), 1u);
  EXPECT_EQ(c.per_class[0].config.score_update, ScoreUpdate::max);
  EXPECT_EQ(c.per_class[0].config.decay, 0.05);  // a flag overrides everywhere
  EXPECT_EQ(c.decay, 0.05);
}

TEST(TrackerConfig, SplitByClassGivesTheSharedTrackerThenOnePerClass) {
  const auto c = apply_config_json(
      {}, nlohmann::json::parse(R"({"preset": "cbmot-score", "per_class": {"car": {"decay": 0.3}}})"),
      "test");
  const auto trackers = split_by_class(c);
  ASSERT_EQ(trackers.size(), 2u);
  EXPECT_FALSE(trackers[0].tracked_classes.contains(ObjectClass::car));
  EXPECT_TRUE(trackers[0].tracked_classes.contains(ObjectClass::barrier));
  EXPECT_FALSE(trackers[0].output_classes.contains(ObjectClass::car));
  EXPECT_EQ(trackers[1].decay, 0.3);
  EXPECT_EQ(split_by_class(*preset("centerpoint")).size(), 1u);
}

TEST(TrackerConfig, PerClassEntriesThatCannotWorkAreErrors) {
  const char* bad[] = {
      R"({"per_class": {"barrier": {}}})",                                 // not written
      R"({"per_class": {"plane": {}}})",                                   // not a class
      R"({"per_class": {"car": {"tracked_classes": ["bus"]}}})",           // classes are fixed per entry
      R"({"per_class": {"car": {"max_boxes_per_sample": 10}}})",           // one limit per sample
      R"({"preset": "cbmot-score", "per_class": {"car": {"decay": 2}}})",  // out of range
      R"({"per_class": ["car"]})",
  };
  for (const char* text : bad)
    EXPECT_THROW(apply_config_json({}, nlohmann::json::parse(text), "t"), ConfigError) << text;
  // Also when a later flag takes the class out of the written or tracked classes.
  auto c = apply_config_json(
      {}, nlohmann::json::parse(R"({"preset": "cbmot-score", "per_class": {"pedestrian": {"decay": 0.1}}})"),
      "t");
  EXPECT_THROW(set_parameter(c, "output_classes", "car"), ConfigError);
  EXPECT_THROW(set_parameter(c, "tracked_classes", "car,bus"), ConfigError);
}

}  // namespace
}  // namespace scoretrack::tracking
