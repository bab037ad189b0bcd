// decay, score_update and score_model act in the score lifecycle only (point_tracker.cpp,
// kalman/score_lifecycle.cpp): with the count lifecycle, validate refuses a value other than the default
// instead of accepting and ignoring it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::tracking {
namespace {

const std::string kSmallModel =
    std::string(SCORETRACK_SOURCE_DIR) + "/tests/tracking/data/score_model_small.json";

// The error of `text` as a config, or "" when it is accepted.
std::string refusal(const nlohmann::json& j) {
  try {
    apply_config_json({}, j, "cfg.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Count-lifecycle configs of both trackers.
const char* const kCountBases[] = {R"({"preset": "centerpoint"})",
                                   R"({"preset": "scoretrack", "lifecycle": "count", "decay": 0})"};

struct KeyCase {
  nlohmann::json value;  // {key: value}
  std::string named;     // how the message names it
  nlohmann::json acts;   // what else the key needs to act in the score lifecycle
};

std::vector<KeyCase> score_keys() {
  return {{{{"decay", 0.3}}, "decay 0.3"},
          {{{"score_update", "max"}}, "score_update max"},
          {{{"score_update", "learned"}}, "score_update learned"},
          {{{"score_model", kSmallModel}}, "score_model " + kSmallModel, {{"score_update", "learned"}}}};
}

TEST(LifecycleKeys, EachScoreKeyIsRefusedWithTheCountLifecycleInBothTrackersNamingTheKey) {
  for (const char* base : kCountBases) {
    EXPECT_EQ(refusal(nlohmann::json::parse(base)), "") << base;
    for (const auto& k : score_keys()) {
      nlohmann::json j = nlohmann::json::parse(base);
      j.update(k.value);
      EXPECT_EQ(refusal(j), "cfg.json: invalid tracker config: " + k.named +
                                " applies to the score lifecycle only (lifecycle is count)")
          << j.dump();
      j["lifecycle"] = "score";  // where they act, they are accepted
      if (!k.acts.is_null()) j.update(k.acts);
      EXPECT_EQ(refusal(j), "") << j.dump();
    }
  }
}

TEST(LifecycleKeys, APerClassEntryIsCheckedWithItsOwnLifecycle) {
  for (const char* base : kCountBases) {
    for (const auto& k : score_keys()) {
      nlohmann::json j = nlohmann::json::parse(base);
      j["per_class"]["car"] = k.value;
      EXPECT_EQ(refusal(j), "cfg.json: invalid tracker config: per_class.car: " + k.named +
                                " applies to the score lifecycle only (lifecycle is count)")
          << j.dump();
      j["per_class"]["car"]["lifecycle"] = "score";
      if (!k.acts.is_null()) j["per_class"]["car"].update(k.acts);
      EXPECT_EQ(refusal(j), "") << j.dump();
    }
  }
  // An entry that switches to the count lifecycle leaves the shared score keys behind: it sets them too.
  EXPECT_EQ(refusal(nlohmann::json::parse(
                R"({"preset": "cbmot-score", "per_class": {"car": {"lifecycle": "count"}}})")),
            "cfg.json: invalid tracker config: per_class.car: decay 0.2 applies to the score lifecycle only "
            "(lifecycle is count)");
  EXPECT_EQ(refusal(nlohmann::json::parse(
                R"({"preset": "cbmot-score", "per_class": {"car": {"lifecycle": "count", "decay": 0}}})")),
            "");
}

TEST(LifecycleKeys, TheSharedKeysAreNamedFirstAndASharedTrackerThatNeverRunsIgnoresNothing) {
  // An entry inherits the shared decay: the message names the shared key, where it was given.
  EXPECT_EQ(
      refusal(nlohmann::json::parse(R"({"preset": "centerpoint", "decay": 0.3, "per_class": {"car": {}}})")),
      "cfg.json: invalid tracker config: decay 0.3 applies to the score lifecycle only (lifecycle is count)");
  // Every written class has a score entry of its own: the shared count tracker is not run, and its decay
  // is the entries' (split_by_class).
  nlohmann::json j = nlohmann::json::parse(R"({"preset": "centerpoint", "decay": 0.3})");
  for (const char* cls : {"car", "truck", "bus", "trailer", "pedestrian", "motorcycle", "bicycle"})
    j["per_class"][cls] = {{"lifecycle", "score"}};
  EXPECT_EQ(refusal(j), "") << j.dump();
  j["per_class"].erase("bicycle");
  EXPECT_NE(refusal(j).find("decay 0.3 applies to the score lifecycle only"), std::string::npos) << j.dump();
}

// A model beside an update other than the learned one is not read either.
TEST(LifecycleKeys, AScoreModelIsRefusedBesideAnUpdateThatDoesNotReadIt) {
  nlohmann::json j = {{"preset", "cbmot-score"}, {"score_model", kSmallModel}};
  EXPECT_EQ(refusal(j), "cfg.json: invalid tracker config: score_model " + kSmallModel +
                            " is read by score_update learned only (score_update is mul)");
  j["score_update"] = "learned";
  EXPECT_EQ(refusal(j), "");
  j["per_class"]["car"] = {{"score_update", "max"}};  // the entry inherits the model it does not read
  EXPECT_EQ(refusal(j), "cfg.json: invalid tracker config: per_class.car: score_model " + kSmallModel +
                            " is read by score_update learned only (score_update is max)");
}

// Flags and grid values are set one by one: the combination is validate's, after the last one.
TEST(LifecycleKeys, SetParameterLeavesTheCombinationToValidate) {
  auto c = *preset("cbmot-score");
  set_parameter(c, "lifecycle", "count");  // decay 0.2 still: moot until the next parameter
  EXPECT_THROW(validate(c), ConfigError);
  set_parameter(c, "decay", "0");
  EXPECT_NO_THROW(validate(c));
  set_parameter(c, "score_update", "add");
  EXPECT_THROW(validate(c), ConfigError);
  EXPECT_THROW(validate_runnable(c), ConfigError);
  // Values out of range are still set_parameter's own errors.
  EXPECT_THROW(set_parameter(c, "decay", "2"), ConfigError);
}

TEST(LifecycleKeys, EveryPresetAndWhatItPrintsAreValid) {
  for (const char* name : {"centerpoint", "cbmot-count", "cbmot-score", "cbmot-fusion",
                           "cbmot-learned-fusion", "scoretrack", "scoretrack-fusion"}) {
    const auto c = preset(name);
    ASSERT_TRUE(c) << name;
    EXPECT_NO_THROW(validate(*c)) << name;
    // --dump-config's text loads back (the count presets print decay 0 and mul).
    const auto printed = to_json(*c);
    EXPECT_EQ(to_json(apply_config_json({}, printed, name)), printed) << name;
  }
}

}  // namespace
}  // namespace scoretrack::tracking
