#include "scoretrack/persist/map_purity.hpp"

#include <gtest/gtest.h>

#include "persist_test_support.hpp"
#include "scoretrack/persist/label_consistency.hpp"

namespace scoretrack::persist {
namespace {

using testing::add_detection;
using testing::make_frame;
using testing::translation_pose;

// A frame's associations: detection i went to objects[i].
FrameAssociations associations(std::vector<std::uint32_t> objects, std::vector<Merge> merges = {}) {
  FrameAssociations f;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    Association a;
    a.detection = i;
    a.object = objects[i];
    f.associations.push_back(a);
  }
  f.merges = std::move(merges);
  return f;
}

TEST(MapPurity, OneMapObjectPerTrueObjectIsPure) {
  PurityCounter c;
  c.add_frame(associations({0, 1}), {0, 1});
  c.add_frame(associations({0, 1}), {0, 1});
  const PurityCounts p = c.finish({0, 1});
  EXPECT_EQ(p.true_objects, 2u);
  EXPECT_EQ(p.map_objects, 2u);
  EXPECT_EQ(p.exactly_one, 2u);
  EXPECT_EQ(p.duplicates, 0u);
  EXPECT_EQ(p.false_positives, 0u);
  EXPECT_EQ(p.missing, 0u);
  EXPECT_DOUBLE_EQ(p.purity(), 1.0);
  EXPECT_DOUBLE_EQ(p.objects_per_true_object(), 1.0);
}

TEST(MapPurity, CountsDuplicatesFalsePositivesAndMissingObjects) {
  PurityCounter c;
  // True object 0 became map objects 0 and 2 (a duplicate); map object 1 holds mostly false positives;
  // true object 1 was detected once, into map object 0, where object 0's detections outvote it.
  c.add_frame(associations({0, 1}), {0, -1});
  c.add_frame(associations({2, 1, 0}), {0, -1, 1});
  c.add_frame(associations({0, 1}), {0, 2});
  const PurityCounts p = c.finish({0, 1, 2});
  EXPECT_EQ(p.true_objects, 3u);  // 0, 1 and 2 were detected
  EXPECT_EQ(p.map_objects, 3u);
  EXPECT_EQ(p.attributed, 2u);       // 0 -> true 0 (2 of 3 detections), 2 -> true 0
  EXPECT_EQ(p.false_positives, 1u);  // map object 1: two false positives against one detection of true 2
  EXPECT_EQ(p.duplicates, 1u);
  EXPECT_EQ(p.exactly_one, 0u);
  EXPECT_EQ(p.missing, 2u);  // true 1 and 2 have no map object of their own
  EXPECT_DOUBLE_EQ(p.purity(), 0.0);
  EXPECT_DOUBLE_EQ(p.objects_per_true_object(), 2.0 / 3.0);
}

TEST(MapPurity, ATieGoesToTheTrueObjectWithTheSmallerIndex) {
  PurityCounter c;
  c.add_frame(associations({0, 0, 0}), {-1, 2, 1});
  const PurityCounts p = c.finish({0});
  EXPECT_EQ(p.attributed, 1u);
  EXPECT_EQ(p.false_positives, 0u);
  EXPECT_EQ(p.exactly_one, 1u);  // true object 1
  EXPECT_EQ(p.missing, 1u);      // true object 2
}

TEST(MapPurity, AMergedRecordsDetectionsMoveToTheSurvivor) {
  PurityCounter c;
  c.add_frame(associations({0}), {0});
  c.add_frame(associations({1}), {0});
  c.add_frame(associations({1}, {{0, 1, 0, 0.5}}), {0});  // record 1 merged into 0
  const PurityCounts p = c.finish({0});
  EXPECT_EQ(p.map_objects, 1u);
  EXPECT_EQ(p.exactly_one, 1u);
  EXPECT_EQ(p.duplicates, 0u);
}

// Through the evaluation: a chair whose second view is shifted so much that the paper's rule stores it twice.
TEST(MapPurity, TheReportShowsTheDuplicateOfTheIouGate) {
  std::vector<OisSequence> input{{"s", {}}};
  std::vector<GroundTruthSequence> truth{{"s", {{"c", "chair", {0, 0, 3}}, {"t", "table", {2, 0, 3}}}, {}}};
  const Eigen::Vector3d size(0.5, 0.5, 0.9);
  for (int i = 0; i < 3; ++i) {
    OisFrame f = make_frame(translation_pose({0, 0, 0}), 0.1 * i);
    add_detection(f, {i == 0 ? 0.0 : 0.2, 0, 3.0}, size, "chair", 0.9, 2.9);  // IoU 0.43 with the first
    add_detection(f, {2.0, 0, 3.0}, size, "table", 0.9, 2.9);
    GroundTruthFrame g;
    g.visible = {{0, 3.0}, {1, 3.6}};
    g.detection_of = {0, 1};
    if (i == 2) {
      add_detection(f, {-1.5, 0, 3.0}, {0.2, 0.2, 0.2}, "cup", 0.5, 2.9);
      g.detection_of.push_back(-1);
    }
    input[0].frames.push_back(std::move(f));
    truth[0].frames.push_back(std::move(g));
  }
  const ConsistencyReport r = evaluate_label_consistency(input, truth, OisConfig{}, {}, "gt.json");
  ASSERT_EQ(r.sequences.size(), 1u);
  const PurityCounts& p = r.sequences[0].purity;
  EXPECT_EQ(p.true_objects, 2u);
  EXPECT_EQ(p.map_objects, 4u);
  EXPECT_EQ(p.duplicates, 1u);
  EXPECT_EQ(p.false_positives, 1u);
  EXPECT_EQ(p.exactly_one, 1u);
  EXPECT_DOUBLE_EQ(p.objects_per_true_object(), 1.5);
  EXPECT_EQ(r.purity.map_objects, 4u);
  const std::string json = consistency_report_json(r);
  EXPECT_NE(
      json.find(
          "\"purity\": {\"true_objects\": 2, \"map_objects\": 4, \"attributed\": 3, \"exactly_one\": 1, "
          "\"duplicates\": 1, \"false_positives\": 1, \"missing\": 0, \"purity\": 0.5"),
      std::string::npos)
      << json;
  EXPECT_NE(format_consistency_table(r).find("map purity"), std::string::npos);
}

}  // namespace
}  // namespace scoretrack::persist
