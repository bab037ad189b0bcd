#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/eval_config.hpp"

namespace scoretrack::eval {
namespace {

nlohmann::ordered_json shipped_config() {
  std::ifstream in(std::string(SCORETRACK_SOURCE_DIR) + "/configs/tracking_nips_2019.json");
  return nlohmann::ordered_json::parse(in);
}

TEST(EvalConfig, DefaultIsTheShippedTrackingNips2019) {
  const EvalConfig cfg = default_eval_config();
  EXPECT_EQ(cfg.source, shipped_config());
  EXPECT_EQ(cfg.class_range[class_index(ObjectClass::car)], 50);
  EXPECT_EQ(cfg.class_range[class_index(ObjectClass::pedestrian)], 40);
  EXPECT_EQ(cfg.dist_th_tp, 2.0);
  EXPECT_EQ(cfg.min_recall, 0.1);
  EXPECT_EQ(cfg.num_thresholds, 40u);
  EXPECT_EQ(cfg.max_boxes_per_sample, 500u);
  EXPECT_EQ(cfg.metric_worst[metric_index(Metric::faf)], 500);
  EXPECT_EQ(cfg.metric_worst[metric_index(Metric::ml)], -1);
}

TEST(EvalConfig, UnknownKeyIsAConfigError) {
  auto j = shipped_config();
  j["dist_ths"] = {0.5, 1.0};
  EXPECT_THROW(eval_config_from_json(j, "x.json"), ConfigError);
}

TEST(EvalConfig, MissingKeyIsAConfigError) {
  auto j = shipped_config();
  j.erase("min_recall");
  try {
    eval_config_from_json(j, "x.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("min_recall"), std::string::npos);
  }
}

TEST(EvalConfig, ClassRangeMustCoverTheSevenClasses) {
  auto j = shipped_config();
  j["class_range"].erase("car");
  EXPECT_THROW(eval_config_from_json(j, "x.json"), ConfigError);
  j = shipped_config();
  j["class_range"]["barrier"] = 30;
  EXPECT_THROW(eval_config_from_json(j, "x.json"), ConfigError);
}

TEST(EvalConfig, OnlyCenterDistanceIsSupported) {
  auto j = shipped_config();
  j["dist_fcn"] = "iou";
  EXPECT_THROW(eval_config_from_json(j, "x.json"), ConfigError);
}

TEST(EvalConfig, CustomValuesAreUsed) {
  auto j = shipped_config();
  j["class_range"]["car"] = 30.5;
  j["num_thresholds"] = 11;
  const auto cfg = eval_config_from_json(j, "x.json");
  EXPECT_EQ(cfg.class_range[class_index(ObjectClass::car)], 30.5);
  EXPECT_EQ(cfg.num_thresholds, 11u);
}

}  // namespace
}  // namespace scoretrack::eval
