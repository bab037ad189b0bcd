// The shipped association preset on an approach scenario written independently of `simulate --ois`
// (approach_fixture.hpp): the map should hold one object per true object where the paper's rule makes
// duplicates, without losing label consistency.
#include <gtest/gtest.h>

#include <cstdio>

#include "approach_fixture.hpp"
#include "scoretrack/persist/label_consistency.hpp"
#include "scoretrack/persist/ois_config.hpp"

namespace scoretrack::persist {
namespace {

struct Pooled {
  PurityCounts purity;
  ConsistencyCounts all, close;  // close: below 1 m
};

Pooled run(const OisConfig& config) {
  Pooled p;
  ConsistencyOptions options;
  options.bin_edges = {0.0, 1.0, 100.0};
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto fixture = testing::make_approach_fixture(seed);
    const auto r = evaluate_label_consistency(fixture.input, fixture.truth, config, options, "fixture");
    p.purity += r.purity;
    const auto add = [](ConsistencyCounts& to, const ConsistencyCounts& c) {
      to.frames += c.frames, to.detected += c.detected, to.ois_correct += c.ois_correct;
      to.baseline_correct += c.baseline_correct;
    };
    add(p.all, r.all);
    add(p.close, r.bins[0]);
  }
  return p;
}

TEST(ApproachFixture, CleanPresetKeepsOneObjectPerTrueObjectAndTheLabels) {
  const Pooled paper = run(*ois_preset("ois"));
  const Pooled clean = run(*ois_preset("ois-clean"));
  const auto show = [](const char* name, const Pooled& p) {
    return std::string(name) + ": purity " + std::to_string(p.purity.purity()) + " (" +
           std::to_string(p.purity.map_objects) + " map objects, " + std::to_string(p.purity.true_objects) +
           " true, " + std::to_string(p.purity.duplicates) + " duplicates, " +
           std::to_string(p.purity.false_positives) + " fp), consistency " +
           std::to_string(p.all.ois_share()) + " all, " + std::to_string(p.close.ois_share()) +
           " below 1 m, baseline " + std::to_string(p.close.baseline_share());
  };
  const std::string summary = show("paper", paper) + "\n" + show("ois-clean", clean);
  RecordProperty("summary", summary);
  std::printf("%s\n", summary.c_str());
  // 6 seeds x 4 headings, the chair always and the table in some of them.
  EXPECT_GE(paper.purity.true_objects, 24u);
  EXPECT_EQ(clean.purity.true_objects, paper.purity.true_objects);
  EXPECT_GE(clean.purity.purity(), 0.95) << summary;
  EXPECT_GE(clean.all.ois_correct, paper.all.ois_correct) << summary;
  EXPECT_GE(clean.close.ois_correct, paper.close.ois_correct) << summary;
  // The detector is what the paper assumes: wrong at close range most of the time the map is right.
  EXPECT_LT(paper.close.baseline_share(), 0.8) << summary;
}

}  // namespace
}  // namespace scoretrack::persist
