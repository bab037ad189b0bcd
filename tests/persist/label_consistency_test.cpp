#include "scoretrack/persist/label_consistency.hpp"

#include <gtest/gtest.h>

#include "persist_test_support.hpp"
#include "scoretrack/core/error.hpp"

namespace scoretrack::persist {
namespace {

using testing::add_detection;
using testing::make_frame;
using testing::translation_pose;

// A chair approached from 3 m: right far away, wrong (and confident) up close, missed in the last frame.
struct Approach {
  std::vector<OisSequence> input;
  std::vector<GroundTruthSequence> truth;
};

Approach make_approach() {
  Approach a;
  OisSequence seq{"approach", {}};
  GroundTruthSequence gt{"approach", {{"c", "chair", {0, 0, 3.0}}}, {}};
  const double distances[] = {3.0, 2.5, 2.0, 1.0, 0.5, 0.4};
  const char* labels[] = {"chair", "chair", "couch", "toilet", "couch", nullptr};
  for (int i = 0; i < 6; ++i) {
    const double d = distances[i];
    OisFrame f = make_frame(translation_pose({0, 0, 3.0 - d}), 0.1 * i);
    GroundTruthFrame g;
    g.visible.push_back({0, d});
    if (labels[i]) {
      add_detection(f, {0, 0, d}, {0.5, 0.5, 0.9}, labels[i], 0.9, d - 0.2);
      g.detection_of.push_back(0);
    }
    if (i == 1) {  // a false positive elsewhere in the image
      add_detection(f, {1.0, 0, 4.0}, {0.2, 0.2, 0.2}, "cup", 0.4, 3.9);
      g.detection_of.push_back(-1);
    }
    seq.frames.push_back(std::move(f));
    gt.frames.push_back(std::move(g));
  }
  a.input.push_back(std::move(seq));
  a.truth.push_back(std::move(gt));
  return a;
}

TEST(LabelConsistency, CountsOisAgainstTheLatestDetectionBaseline) {
  const Approach a = make_approach();
  ConsistencyOptions options;
  options.bin_edges = {0.0, 1.5, 3.5};
  const ConsistencyReport r = evaluate_label_consistency(a.input, a.truth, OisConfig{}, options, "gt.json");
  // OIS keeps "chair" from the first frame throughout; the baseline is right only in frames 0 and 1.
  EXPECT_EQ(r.all.frames, 6u);
  EXPECT_EQ(r.all.detected, 6u);
  EXPECT_EQ(r.all.ois_correct, 6u);
  EXPECT_EQ(r.all.baseline_correct, 2u);
  ASSERT_EQ(r.bins.size(), 2u);
  EXPECT_EQ(r.bins[0].frames, 3u);  // 1.0, 0.5, 0.4 m
  EXPECT_EQ(r.bins[0].baseline_correct, 0u);
  EXPECT_EQ(r.bins[1].frames, 3u);
  EXPECT_EQ(r.bins[1].baseline_correct, 2u);
  ASSERT_EQ(r.sequences.size(), 1u);
  EXPECT_EQ(r.sequences[0].all.ois_correct, 6u);
  const std::string table = format_consistency_table(r);
  EXPECT_NE(table.find("100.0%"), std::string::npos) << table;
  EXPECT_NE(consistency_report_json(r).find("\"baseline_correct\": 2"), std::string::npos);
}

TEST(LabelConsistency, ObjectIsWrongUntilItsFirstDetection) {
  Approach a = make_approach();
  // The first two frames lose their detections of the chair.
  for (int i = 0; i < 2; ++i) {
    a.input[0].frames[i].detections.erase(a.input[0].frames[i].detections.begin());
    a.truth[0].frames[i].detection_of.erase(a.truth[0].frames[i].detection_of.begin());
  }
  const ConsistencyReport r = evaluate_label_consistency(a.input, a.truth, OisConfig{}, {}, "gt.json");
  EXPECT_EQ(r.all.frames, 6u);
  EXPECT_EQ(r.all.detected, 4u);
  EXPECT_EQ(r.all.ois_correct, 0u);  // first seen as "couch" at 2 m, and nothing better came
  EXPECT_EQ(r.all.baseline_correct, 0u);
}

TEST(LabelConsistency, MismatchedTruthIsAnInputErrorNamingTheSequence) {
  Approach a = make_approach();
  a.truth[0].frames.pop_back();
  try {
    evaluate_label_consistency(a.input, a.truth, OisConfig{}, {}, "gt.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gt.json: sequence 'approach'"), std::string::npos) << e.what();
  }
  a = make_approach();
  a.truth[0].frames[1].detection_of.pop_back();
  EXPECT_THROW(evaluate_label_consistency(a.input, a.truth, OisConfig{}, {}, "gt.json"), InputError);
  a = make_approach();
  a.truth[0].name = "other";
  EXPECT_THROW(evaluate_label_consistency(a.input, a.truth, OisConfig{}, {}, "gt.json"), InputError);
}

TEST(LabelConsistency, GroundTruthFileErrorsNameThePlace) {
  const std::string doc =
      R"({"sequences": [{"name": "s", "objects": [{"id": "c", "label": "chair", "position": [0, 0, 0]}],
          "frames": [{"visible": [], "detections": []}, {"visible": [{"object": "x", "distance": 1}], "detections": []}]}]})";
  try {
    parse_ois_ground_truth(doc, "gt.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("gt.json"), std::string::npos) << m;
    EXPECT_NE(m.find("frame 1"), std::string::npos) << m;
    EXPECT_NE(m.find("'x'"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace scoretrack::persist
