#include "scoretrack/tracking/score_model.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/tracking/kalman/score_lifecycle.hpp"
#include "scoretrack/tracking/point_tracker.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::tracking {
namespace {

const std::string kSmallModel =
    std::string(SCORETRACK_SOURCE_DIR) + "/tests/tracking/data/score_model_small.json";

// The network in float64 from the file's numbers: an independent evaluation to compare with.
double forward_double(const nlohmann::json& model, double t, double d) {
  std::vector<double> x{t, d};
  for (const auto& l : model["layers"]) {
    std::vector<double> y;
    for (std::size_t r = 0; r < l["weight"].size(); ++r) {
      double v = l["bias"][r].get<double>();
      for (std::size_t c = 0; c < x.size(); ++c) v += l["weight"][r][c].get<double>() * x[c];
      const std::string a = l["activation"];
      if (a == "leaky_relu") v = v > 0 ? v : v * l["negative_slope"].get<double>();
      if (a == "relu") v = std::max(v, 0.0);
      if (a == "tanh") v = std::tanh(v);
      if (a == "sigmoid") v = 1 / (1 + std::exp(-v));
      y.push_back(v);
    }
    x = y;
  }
  return x[0];
}

nlohmann::json small_model_json() {
  std::ifstream in(kSmallModel);
  return nlohmann::json::parse(in);
}

TEST(ScoreModel, FloatInferenceAgreesWithADoubleEvaluationOfTheSameWeights) {
  const auto j = small_model_json();
  const auto model = ScoreModel::load(kSmallModel);
  ASSERT_EQ(model.layers().size(), 4u);
  double spread = 0;
  for (double t = 0; t <= 1.0; t += 0.05) {
    for (double d = 0; d <= 1.0; d += 0.05) {
      const double want = forward_double(j, static_cast<float>(t), static_cast<float>(d));
      EXPECT_NEAR(model.score(t, d), want, 1e-6) << t << " " << d;
      spread = std::max(spread, std::abs(want - forward_double(j, 0.5, 0.5)));
    }
  }
  EXPECT_GT(spread, 0.3);  // the model is not a constant: the comparison means something
}

TEST(ScoreModel, WritesTheModelBackAsItReadIt) {
  const auto model = ScoreModel::load(kSmallModel);
  const auto again = ScoreModel::from_json(model.to_json(), "copy");
  for (double t : {0.0, 0.3, 0.71, 1.0})
    for (double d : {0.0, 0.45, 0.9}) EXPECT_EQ(model.score(t, d), again.score(t, d));
  EXPECT_EQ(model.to_json(), again.to_json());
}

std::string load_error(const std::string& text) {
  // One file per process: ctest runs the tests that call this in processes of their own at once.
  const auto path = std::filesystem::temp_directory_path() /
                    ("scoretrack_bad_score_model_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(path);
    out << text;
  }
  try {
    ScoreModel::load(path.string());
  } catch (const ConfigError& e) {
    std::filesystem::remove(path);
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    return what;
  }
  std::filesystem::remove(path);
  return "no error";
}

std::string with_first_layer(const std::function<void(nlohmann::json&)>& change) {
  auto j = small_model_json();
  change(j["layers"][0]);
  return j.dump();
}

TEST(ScoreModel, BadFilesAreOneLineErrorsNamingTheFileAndThePlace) {
  EXPECT_THROW(ScoreModel::load("/nonexistent/model.json"), ConfigError);
  EXPECT_NE(load_error("{\"format\": ").find("malformed JSON"), std::string::npos);
  EXPECT_NE(load_error("[1, 2]").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(load_error(R"({"format": "x", "version": 1, "layers": []})").find("format"), std::string::npos);
  EXPECT_NE(load_error(with_first_layer([](auto& l) { l["in"] = 3; })).find("layers[0]"), std::string::npos);
  EXPECT_NE(load_error(with_first_layer([](auto& l) { l["weight"].erase(0); })).find("layers[0].weight"),
            std::string::npos);
  EXPECT_NE(load_error(with_first_layer([](auto& l) { l["bias"].push_back(0.5); })).find("layers[0].bias"),
            std::string::npos);
  EXPECT_NE(load_error(with_first_layer([](auto& l) { l["weight"][1][0] = "NaN"; })).find("weight[1][0]"),
            std::string::npos);
  EXPECT_NE(load_error(with_first_layer([](auto& l) { l["bias"][2] = 1e300; })).find("finite"),
            std::string::npos);
  EXPECT_NE(load_error(with_first_layer([](auto& l) { l["activation"] = "gelu"; })).find("gelu"),
            std::string::npos);
  auto j = small_model_json();
  j["layers"].erase(3);  // the last layer then gives 4 outputs
  EXPECT_NE(load_error(j.dump()).find("expected 1"), std::string::npos);
  j = small_model_json();
  j["layers"].erase(1);  // layer 1 then takes 6 inputs where it has 5
  EXPECT_NE(load_error(j.dump()).find("layers[1]"), std::string::npos);
}

TEST(ScoreModel, AnUnknownTopLevelKeyIsRefusedNamingTheKey) {
  auto j = small_model_json();
  j["tabel"] = 1;  // a misspelt "table" beside the layers
  const auto what = load_error(j.dump());
  EXPECT_NE(what.find("top level: unknown key \"tabel\""), std::string::npos) << what;
}

TEST(ScoreModel, AModelWhoseOutputsCanLeaveZeroToOneIsRefusedAtLoad) {
  for (const char* activation : {"identity", "relu", "tanh", "leaky_relu"}) {
    auto j = small_model_json();
    j["layers"][3]["activation"] = activation;
    if (std::string(activation) != "leaky_relu") j["layers"][3].erase("negative_slope");
    const auto what = load_error(j.dump());
    EXPECT_NE(what.find("layers[3].activation: the last layer must be \"sigmoid\""), std::string::npos)
        << activation << ": " << what;
  }
  const auto table = [](double v) {
    nlohmann::json values = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) values.push_back({0.5, 0.5, 0.5});
    values[1][2] = v;
    return nlohmann::json{
        {"format", "scoretrack-score-model"}, {"version", 1}, {"table", {{"bins", 2}, {"values", values}}}}
        .dump();
  };
  EXPECT_EQ(load_error(table(1.0)), "no error");
  EXPECT_EQ(load_error(table(0.0)), "no error");
  for (double v : {5.0, -0.01, 1.0001}) {
    const auto what = load_error(table(v));
    EXPECT_NE(what.find("table.values[1][2]: must be in [0, 1]"), std::string::npos) << v << ": " << what;
  }
  // What learn-update writes and the shipped model still load.
  EXPECT_NO_THROW(ScoreModel::load(kSmallModel));
}

TrackerConfig learned_config(double decay) {
  TrackerConfig c = *preset("cbmot-score");
  set_parameter(c, "score_update", "learned");
  set_parameter(c, "score_model", kSmallModel);
  set_parameter(c, "decay", std::to_string(decay));
  return c;
}

TEST(LearnedScoreUpdate, ThePointTrackerFeedsTheDecayedTrackScoreAndTheDetectionScore) {
  const auto c = learned_config(0.1);
  const auto model = ScoreModel::load(kSmallModel);
  PointTracker tracker(c);
  Box b;
  b.name = ObjectClass::car;
  b.translation = {10, 20, 1};
  b.score = 0.8;
  tracker.step(std::span<const Box>(&b, 1), 0.0);
  double want = 0.8;
  for (double det : {0.3, 0.9, 0.05}) {
    b.score = det;
    const auto& out = tracker.step(std::span<const Box>(&b, 1), 0.5);
    ASSERT_EQ(out.size(), 1u);
    want = static_cast<double>(model.score(std::clamp(want - 0.1, 0.0, 1.0), det));
    EXPECT_EQ(out[0].box.score, want);
  }
}

TEST(LearnedScoreUpdate, TheKalmanLifecycleUsesTheSameRule) {
  const auto c = learned_config(0.2);
  const auto model = ScoreModel::load(kSmallModel);
  kalman::LifeState old;
  old.score = 0.15;
  EXPECT_EQ(kalman::matched(c, old, 0.7).score, static_cast<double>(model.score(0.0, 0.7)));  // clipped
  old.score = 0.9;
  EXPECT_EQ(kalman::matched(c, old, 0.4).score, static_cast<double>(model.score(0.9 - 0.2, 0.4)));
}

TEST(LearnedScoreUpdate, NeedsAModelBeforeATrackerRuns) {
  TrackerConfig c = *preset("cbmot-learned-fusion");
  EXPECT_EQ(c.score_update, ScoreUpdate::learned);
  EXPECT_EQ(c.max_age, 6);
  EXPECT_EQ(c.decay, 0.0);
  EXPECT_TRUE(c.fusion.has_value());
  EXPECT_NO_THROW(validate(c));
  try {
    validate_runnable(c);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--score-model"), std::string::npos) << e.what();
  }
  set_parameter(c, "score_model", kSmallModel);
  EXPECT_NO_THROW(validate_runnable(c));
  EXPECT_EQ(to_json(c)["score_model"], kSmallModel);
  EXPECT_THROW(set_parameter(c, "score_model", "/nonexistent.json"), ConfigError);
}

TEST(LearnedScoreUpdate, ClosedFormConfigsPrintWithoutAModelKey) {
  for (const char* name : {"centerpoint", "cbmot-count", "cbmot-score", "cbmot-fusion"})
    EXPECT_FALSE(to_json(*preset(name)).contains("score_model")) << name;
}

}  // namespace
}  // namespace scoretrack::tracking
