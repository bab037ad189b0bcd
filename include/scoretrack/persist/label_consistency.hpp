#pragma once
// The label-consistency experiment: in every frame in which a ground-truth object is in view, does the map
// hold its true label? The object's map entry is the record its most recent detection was associated with;
// OIS counts that record's label, the baseline the most recent detection's own label (what a per-frame
// detector says). Both are wrong until the object's first detection. Counted per camera-to-object distance.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "scoretrack/persist/map_purity.hpp"
#include "scoretrack/persist/ois_config.hpp"
#include "scoretrack/persist/ois_input.hpp"

namespace scoretrack::persist {

struct GroundTruthObject {
  std::string id;
  std::string label;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, box centre
};

struct VisibleObject {
  std::size_t object = 0;  // index into GroundTruthSequence::objects
  double distance = 0.0;   // m, camera centre to object centre
};

struct GroundTruthFrame {
  std::vector<VisibleObject> visible;  // the objects in view
  std::vector<std::ptrdiff_t>
      detection_of;  // per input detection: its object's index, or -1 (false positive)
};

struct GroundTruthSequence {
  std::string name;
  std::vector<GroundTruthObject> objects;
  std::vector<GroundTruthFrame> frames;  // one per input frame
};

std::vector<GroundTruthSequence> read_ois_ground_truth(const std::filesystem::path& path);
std::vector<GroundTruthSequence> parse_ois_ground_truth(const std::string& text, const std::string& file);

struct ConsistencyOptions {
  std::vector<double> bin_edges{0.3, 0.6, 1.0, 1.5, 2.0, 2.5, 3.0001};  // m, increasing
};

// Throws ConfigError unless the bin edges are at least two, finite and increasing.
void validate(const ConsistencyOptions& options);

struct ConsistencyCounts {
  std::size_t frames = 0;       // (object, frame) pairs in view
  std::size_t detected = 0;     // the object had been detected at least once
  std::size_t ois_correct = 0;  // its OIS label was the true label
  std::size_t baseline_correct = 0;
  double ois_share() const { return frames ? double(ois_correct) / double(frames) : 0.0; }
  double baseline_share() const { return frames ? double(baseline_correct) / double(frames) : 0.0; }
};

struct ConsistencyReport {
  std::vector<double> bin_edges;
  std::vector<ConsistencyCounts> bins;  // bin i: [edge i, edge i+1)
  ConsistencyCounts all;                // every in-view pair, including those outside the bins
  PurityCounts purity;                  // of the final maps, summed over the sequences
  struct PerSequence {
    std::string name;
    std::vector<ConsistencyCounts> bins;
    ConsistencyCounts all;
    PurityCounts purity;
  };
  std::vector<PerSequence> sequences;
};

// Runs a fresh map over each sequence and counts label consistency and, of the final map, its purity.
// Sequences are paired by name; frame counts must agree (InputError otherwise).
ConsistencyReport evaluate_label_consistency(const std::vector<OisSequence>& input,
                                             const std::vector<GroundTruthSequence>& truth,
                                             const OisConfig& config, const ConsistencyOptions& options,
                                             const std::string& truth_file);

std::string format_consistency_table(const ConsistencyReport& report);
std::string consistency_report_json(const ConsistencyReport& report);

}  // namespace scoretrack::persist
