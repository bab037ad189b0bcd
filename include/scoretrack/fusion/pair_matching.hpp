#pragma once
// Matching the two sources' tracklets of a frame (fusion.py create_distance_matrix and its assignment):
// a pair is allowed when both have the same class and their 2-D centre distance is within the class gate
// scaled by the first tracklet's speed relative to the scene's median speed of its class and attribute.
#include <array>
#include <vector>

#include "scoretrack/fusion/fusion_frame.hpp"
#include "scoretrack/tracking/fusion_config.hpp"

namespace scoretrack::fusion {

// The gate factor vel_dev of fusion.py 87-92: median 0 gives 1 for a standing tracklet and v_max for a
// moving one; otherwise clip((speed / median) ** v_weight, v_min, v_max).
double velocity_gate_factor(double speed, double median, const tracking::FusionConfig& config);

struct PairMatch {
  int first = 0;
  int second = 0;
};

// For each first tracklet its matched second tracklet or -1.
//   greedy: fusion.py greedy_assignment: first tracklets in list order each take the nearest free allowed
//           second tracklet, the lowest index on ties.
//   hungarian: the largest number of allowed matches, among those the smallest total distance (fusion.py's
//           Hungarian branch iterates scipy's (rows, cols) tuple as pairs and cannot run as written).
// Pairs are looked up through a sort by x within each class, so frames of thousands of tracklets stay cheap.
class PairMatcher {
 public:
  explicit PairMatcher(const tracking::FusionConfig& config) : config_(config) {}
  const std::vector<int>& match(const FusionFrame& frame);

 private:
  struct Candidate {
    int second;
    double distance;
  };
  void collect_allowed(const FusionFrame& frame);
  void greedy();
  void hungarian();

  tracking::FusionConfig config_;
  std::vector<int> first_to_second_;
  // allowed pairs of each first tracklet, by ascending second index
  std::vector<std::vector<Candidate>> allowed_;
  std::vector<int> order_;  // second tracklets sorted by (class, x)
  std::vector<unsigned char> taken_;
};

}  // namespace scoretrack::fusion
