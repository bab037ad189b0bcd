#include "scoretrack/tracking/score_training.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scoretrack/core/error.hpp"

namespace scoretrack::tracking {
namespace {

// Pairs of a simple rule (a true positive when the detection score is high), both labels present.
std::vector<TrainingPair> rule_pairs(int n) {
  std::vector<TrainingPair> pairs;
  for (int i = 0; i < n; ++i) {
    const double t = std::fmod(0.37 * i, 1.0), d = std::fmod(0.61 * i + 0.13, 1.0);
    pairs.push_back({t, d, d > 0.45});
  }
  return pairs;
}

std::string train(const std::vector<TrainingPair>& pairs, NetworkTrainingOptions o) {
  return fit_network(pairs, o).to_json().dump();
}

NetworkTrainingOptions small_options() {
  NetworkTrainingOptions o;
  o.epochs = 3;
  o.seed = 11;
  o.confident_pairs = 300;  // with 700 pairs a batch of 1 055 rows: chunks of 263 and 264, tiles padded
  return o;
}

bool cpu_has(const char* feature) {
  __builtin_cpu_init();
  if (std::string(feature) == "avx2") return __builtin_cpu_supports("avx2");
  return __builtin_cpu_supports("avx512f");
}

TEST(ScoreTraining, EveryKernelAndThreadCountGivesTheSameWeights) {
  const auto pairs = rule_pairs(700);
  auto o = small_options();
  o.kernel = TrainingKernel::generic;
  o.threads = 1;
  const std::string reference = train(pairs, o);
  for (const int threads : {1, 2, 3, 4}) {
    o.threads = threads;
    o.kernel = TrainingKernel::automatic;
    EXPECT_EQ(train(pairs, o), reference) << "automatic kernel, " << threads << " threads";
    o.kernel = TrainingKernel::generic;
    EXPECT_EQ(train(pairs, o), reference) << "generic kernel, " << threads << " threads";
    if (cpu_has("avx2")) {
      o.kernel = TrainingKernel::avx2;
      EXPECT_EQ(train(pairs, o), reference) << "AVX2 kernel, " << threads << " threads";
    }
    if (cpu_has("avx512f")) {
      o.kernel = TrainingKernel::avx512;
      EXPECT_EQ(train(pairs, o), reference) << "AVX-512 kernel, " << threads << " threads";
    }
  }
  o.seed = 12;
  EXPECT_NE(train(pairs, o), reference);
}

TEST(ScoreTraining, KernelsAgreeForLayerSizesOffTheirBlocks) {
  // Hidden sizes that are no multiple of any register block, so every remainder path runs.
  const auto pairs = rule_pairs(500);
  auto o = small_options();
  o.hidden = {7, 13, 5};
  o.kernel = TrainingKernel::generic;
  const std::string reference = train(pairs, o);
  o.kernel = TrainingKernel::automatic;
  EXPECT_EQ(train(pairs, o), reference);
  if (cpu_has("avx2")) {
    o.kernel = TrainingKernel::avx2;
    EXPECT_EQ(train(pairs, o), reference);
  }
}

TEST(ScoreTraining, TheLossFallsOnALearnableRule) {
  const auto pairs = rule_pairs(2000);
  auto o = small_options();
  o.epochs = 100;
  o.dropout = 0.0f;
  o.confident_pairs = 0;
  o.learning_rate = 0.5f;  // the default's 0.01 needs hundreds of epochs to move
  std::vector<double> losses;
  o.progress = [&](int, double loss) { losses.push_back(loss); };
  const auto model = fit_network(pairs, o);
  ASSERT_EQ(losses.size(), 100u);
  EXPECT_LT(losses.back(), 0.5 * losses.front())
      << losses.front() << " " << losses[50] << " " << losses.back();
  EXPECT_GT(model.score(0.5, 0.9), model.score(0.5, 0.1));
}

TEST(ScoreTraining, AKernelTheCpuLacksIsAConfigError) {
  if (cpu_has("avx512f")) GTEST_SKIP() << "this CPU has AVX-512";
  auto o = small_options();
  o.kernel = TrainingKernel::avx512;
  EXPECT_THROW(fit_network(rule_pairs(100), o), ConfigError);
}

}  // namespace
}  // namespace scoretrack::tracking
