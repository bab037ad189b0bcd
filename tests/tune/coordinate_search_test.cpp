#include "scoretrack/tune/coordinate_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "search_objective.hpp"

namespace scoretrack::tune {
namespace {

using namespace testing;  // the shared test objective (search_objective.hpp)

TEST(CoordinateSearch, FindsEachClassesOwnOptimumOfASeparableObjective) {
  const auto base = kalman_base();
  std::size_t calls = 0;
  const BatchEvaluator evaluate = [&](const std::vector<tracking::TrackerConfig>& configs) {
    std::vector<std::optional<Score>> out;
    for (const auto& c : configs) {
      ++calls;
      out.push_back(objective(c));
    }
    return out;
  };
  const auto result = coordinate_search(base, objective(base), kKeys, evaluate, 12);
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    EXPECT_NEAR(std::log(result.config.kalman.classes[c].noise.position / optimum_r_pos(c)), 0.0, 0.05)
        << kClassNames[c];
  }
  EXPECT_NEAR(result.config.decay, 0.3, 0.01);
  EXPECT_GT(result.score.overall, objective(base).overall);
  EXPECT_EQ(result.evaluations, calls);
  EXPECT_EQ(result.rounds, 12u);
  // Against a brute force over the same grid of r_pos values for one class: no grid point is better.
  double best_grid = -1e9;
  for (double r = 0.05; r < 5.0; r *= 1.01)
    best_grid = std::max(best_grid, 1.0 - std::pow(std::log(r / optimum_r_pos(2)), 2));
  EXPECT_GE(result.score.classes[2] + 0.01, best_grid - std::pow(result.config.decay - 0.3, 2));
}

TEST(CoordinateSearch, IsDeterministicAndStopsWhenTheBudgetIsSpent) {
  const auto base = kalman_base();
  const auto run = [&](std::size_t budget) {
    std::size_t used = 0;
    const BatchEvaluator evaluate = [&](const std::vector<tracking::TrackerConfig>& configs) {
      std::vector<std::optional<Score>> out;
      for (const auto& c : configs)
        out.push_back(used < budget ? std::optional<Score>(objective(c)) : std::nullopt), ++used;
      return out;
    };
    return coordinate_search(base, objective(base), kKeys, evaluate, 50);
  };
  const auto a = run(1000), b = run(1000);
  EXPECT_EQ(tracking::to_json(a.config), tracking::to_json(b.config));
  EXPECT_FALSE(a.budget_spent);
  const auto cut = run(7);
  EXPECT_TRUE(cut.budget_spent);
  EXPECT_LE(cut.evaluations, 7u);
  EXPECT_GE(cut.score.overall, objective(base).overall);  // never worse than the start
}

// decay acts in the score lifecycle only: from a count-lifecycle base it is not searched, and the search
// runs its rounds without ever trying a config validate would refuse.
TEST(CoordinateSearch, ACountLifecycleBaseSearchesEveryKeyButDecay) {
  auto base = kalman_base();
  const auto names = [](const std::vector<SearchKey>& keys) {
    std::vector<std::string> out;
    for (const auto& k : keys) out.push_back(k.name);
    return out;
  };
  auto all = names(kalman_search_keys());
  EXPECT_EQ(names(kalman_search_keys(base)), all);  // the score lifecycle: decay too
  tracking::set_parameter(base, "lifecycle", "count");
  tracking::set_parameter(base, "decay", "0");
  tracking::validate(base);
  std::erase(all, "decay");
  EXPECT_EQ(names(kalman_search_keys(base)), all);

  std::size_t calls = 0;
  const BatchEvaluator evaluate = [&](const std::vector<tracking::TrackerConfig>& configs) {
    std::vector<std::optional<Score>> out;
    for (const auto& c : configs) {
      ++calls;
      EXPECT_NO_THROW(tracking::validate(c));
      EXPECT_EQ(c.decay, 0.0);
      out.push_back(objective(c));
    }
    return out;
  };
  const auto result = coordinate_search(base, objective(base), kalman_search_keys(base), evaluate, 3);
  EXPECT_EQ(result.rounds, 3u);
  EXPECT_EQ(result.evaluations, calls);
  EXPECT_GT(calls, 0u);
  EXPECT_EQ(result.config.lifecycle, tracking::Lifecycle::count);
}

}  // namespace
}  // namespace scoretrack::tune
