#include "scoretrack/tune/nlopt_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "search_objective.hpp"

namespace scoretrack::tune {
namespace {

using namespace testing;  // the shared test objective (search_objective.hpp)

BatchEvaluator counting(std::size_t& calls, std::size_t budget = 100000) {
  return [&calls, budget](const std::vector<tracking::TrackerConfig>& configs) {
    std::vector<std::optional<Score>> out;
    for (const auto& c : configs) {
      out.push_back(calls < budget ? std::optional<Score>(objective(c)) : std::nullopt);
      ++calls;
    }
    return out;
  };
}

TEST(NloptSearch, EveryMethodClimbsTowardsTheOptimumOfASmoothObjective) {
  const auto base = kalman_base();
  for (const auto method : {NloptMethod::bobyqa, NloptMethod::neldermead, NloptMethod::sbplx}) {
    std::size_t calls = 0;
    const auto r = nlopt_search(base, objective(base), kKeys, counting(calls), method, 3000);
    EXPECT_GT(r.score.overall, objective(base).overall + 0.1) << static_cast<int>(method);
    EXPECT_NEAR(r.config.decay, 0.3, 0.05) << static_cast<int>(method);
    EXPECT_NEAR(std::log(r.config.kalman.classes[0].noise.position / 0.2), 0.0, 0.2)
        << static_cast<int>(method);
    EXPECT_EQ(r.evaluations, calls);
    EXPECT_DOUBLE_EQ(r.score.overall, objective(r.config).overall);  // the score belongs to the config
    EXPECT_FALSE(r.budget_spent);
  }
}

TEST(NloptSearch, IsDeterministicStopsWhenTheBudgetIsSpentAndNeverEndsBelowTheStart) {
  const auto base = kalman_base();
  std::size_t c1 = 0, c2 = 0, c3 = 0;
  const auto a = nlopt_search(base, objective(base), kKeys, counting(c1), NloptMethod::bobyqa, 500);
  const auto b = nlopt_search(base, objective(base), kKeys, counting(c2), NloptMethod::bobyqa, 500);
  EXPECT_EQ(tracking::to_json(a.config), tracking::to_json(b.config));
  EXPECT_EQ(c1, c2);
  const auto cut = nlopt_search(base, objective(base), kKeys, counting(c3, 5), NloptMethod::bobyqa, 500);
  EXPECT_TRUE(cut.budget_spent);
  EXPECT_EQ(cut.evaluations, 5u);
  EXPECT_GE(cut.score.overall, objective(base).overall);
  // A start already at the optimum is kept: nothing scores better.
  auto top = base;
  tracking::set_parameter(top, "decay", "0.3");
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c)
    tracking::set_parameter(top, "kalman.r_pos." + std::string(kClassNames[c]),
                            std::to_string(optimum_r_pos(c)));
  std::size_t c4 = 0;
  const auto kept = nlopt_search(top, objective(top), kKeys, counting(c4), NloptMethod::sbplx, 200);
  EXPECT_EQ(tracking::to_json(kept.config), tracking::to_json(top));
  EXPECT_GT(c4, 1u);
}

// What a resumed tune relies on: the configs asked for depend only on the scores given back, so a rerun
// with a larger budget asks for the same configs first (the state file answers them) and then goes on.
TEST(NloptSearch, ARerunAsksForTheSameConfigsInTheSameOrderAndTheFirstIsTheStart) {
  const auto base = kalman_base();
  for (const auto method : {NloptMethod::bobyqa, NloptMethod::neldermead, NloptMethod::sbplx}) {
    const auto requests = [&](std::size_t budget) {
      std::vector<std::string> asked;
      const BatchEvaluator evaluate = [&](const std::vector<tracking::TrackerConfig>& configs) {
        std::vector<std::optional<Score>> out;
        for (const auto& c : configs) {
          if (asked.size() >= budget) {
            out.push_back(std::nullopt);
            continue;
          }
          asked.push_back(tracking::to_json(c).dump());
          out.push_back(objective(c));
        }
        return out;
      };
      (void)nlopt_search(base, objective(base), kKeys, evaluate, method, 1000);
      return asked;
    };
    const auto first = requests(15), rerun = requests(60);
    ASSERT_EQ(first.size(), 15u);
    ASSERT_GT(rerun.size(), first.size());
    EXPECT_EQ(std::vector<std::string>(rerun.begin(), rerun.begin() + 15), first) << static_cast<int>(method);
    // NLopt starts at the start point: that config, bit for bit (no exp(log(v)) rounding), is asked first.
    EXPECT_EQ(first.front(), tracking::to_json(base).dump()) << static_cast<int>(method);
  }
}

TEST(NloptSearch, AnErrorOfTheEvaluatorIsRethrownAsItself) {
  const auto base = kalman_base();
  const BatchEvaluator failing =
      [](const std::vector<tracking::TrackerConfig>&) -> std::vector<std::optional<Score>> {
    throw std::runtime_error("evaluation failed: disk full");
  };
  try {
    (void)nlopt_search(base, objective(base), kKeys, failing, NloptMethod::bobyqa, 100);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "evaluation failed: disk full");
  }
}

TEST(NloptSearch, MethodNames) {
  EXPECT_EQ(nlopt_method("bobyqa"), NloptMethod::bobyqa);
  EXPECT_EQ(nlopt_method("neldermead"), NloptMethod::neldermead);
  EXPECT_EQ(nlopt_method("sbplx"), NloptMethod::sbplx);
  EXPECT_FALSE(nlopt_method("coordinate"));
  EXPECT_FALSE(nlopt_method("BOBYQA"));
}

}  // namespace
}  // namespace scoretrack::tune
