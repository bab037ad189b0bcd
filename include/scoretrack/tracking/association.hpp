#pragma once
// Detection-to-tracklet association within one class. The cost of a pair is the 2-D centre distance
// computed in float32 exactly as the reference trackers' numpy code does; pairs farther apart than the
// class gate are forbidden.
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::tracking {

struct Point2f {
  float x = 0;
  float y = 0;
};

// sqrt((t - d)^2 summed) in float32, without fused multiply-add (the build sets -ffp-contract=off).
inline float center_distance(Point2f track, Point2f det) {
  const float dx = track.x - det.x;
  const float dy = track.y - det.y;
  return std::sqrt(dx * dx + dy * dy);
}

struct AssociationProblem {
  std::span<const Point2f> detections;  // in serving order
  std::span<const Point2f> tracks;      // in tracklet-list order
  float gate = 0;                       // a pair is allowed iff distance <= gate
};

struct Match {
  int detection = 0;
  int track = 0;
};

class Associator {
 public:
  virtual ~Associator() = default;
  // Matches ordered by detection index.
  virtual std::vector<Match> associate(const AssociationProblem& problem) = 0;
};

// CenterPoint's greedy_assignment: detections in serving order each take the nearest free allowed
// tracklet (the lowest tracklet index on ties). Greedy by detection, not by globally smallest distance.
// Large problems (long-lived tracklets of many false positives) use a uniform grid with cells of the
// gate's size, so each detection looks at the tracklets of its 3 x 3 neighbourhood only; the result is
// the same as the full scan.
class GreedyAssociator final : public Associator {
 public:
  explicit GreedyAssociator(std::size_t min_pairs_for_grid = 4096)
      : min_pairs_for_grid_(min_pairs_for_grid) {}
  std::vector<Match> associate(const AssociationProblem& problem) override;

 private:
  std::vector<Match> associate_with_grid(const AssociationProblem& problem);
  std::size_t min_pairs_for_grid_;
  std::vector<unsigned char> taken_;
  std::vector<std::pair<std::int64_t, int>> cells_;  // (cell key, tracklet index), sorted
};

// Optimal assignment over the allowed pairs: the largest number of matches, and among those the
// smallest total distance.
class HungarianAssociator final : public Associator {
 public:
  std::vector<Match> associate(const AssociationProblem& problem) override;
};

std::unique_ptr<Associator> make_associator(AssociationMethod method);

// Solves the rectangular assignment problem on a dense row-major cost matrix (rows x cols), assigning
// min(rows, cols) pairs at minimum total cost. Returns for each row its column or -1.
std::vector<int> solve_assignment(std::span<const double> cost, int rows, int cols);

}  // namespace scoretrack::tracking
