#pragma once
// py-motmetrics' MOTAccumulator.update for one scene: carry-forward of previous correspondences, then
// a min-cost assignment of the rest, with MATCH / SWITCH / MISS / FP events.
#include <cstdint>
#include <span>
#include <vector>

#include "scoretrack/eval/linear_sum_assignment.hpp"

namespace scoretrack::eval {

// Which motmetrics release to reproduce. v1_4 (the devkit's pin since 2025): only a pairing matched in
// the immediately preceding update is carried forward, forbidden pairs cost 2*r*c+1. v1_1 (<= 1.1.3, the
// CenterPoint/CBMOT era): any earlier pairing is carried forward, forbidden pairs cost 2*max+1.
enum class MotmetricsCompat { v1_4, v1_1 };

enum class GtEvent : std::uint8_t { match, switch_, miss };

// Events of one update call. gt[i] / gt_distance[i] for the i-th GT object; hyp_event[j] is 1 for a
// MATCH, 2 for a SWITCH and 0 for an FP of the j-th hypothesis. `noraw_distances` lists the D column of
// the frame's non-RAW events in the accumulator's event order (0 for MISS / FP), for exact MOTP sums.
struct FrameEvents {
  std::vector<GtEvent> gt;
  std::vector<double> gt_distance;
  std::vector<std::int32_t> gt_partner;  // index of the hypothesis matched to GT i, -1 for a MISS
  std::vector<std::uint8_t> hyp_event;
  std::vector<double> noraw_distances;
};

class MotAccumulator {
 public:
  MotAccumulator(std::uint32_t num_gt_ids, MotmetricsCompat compat);

  // distances: oids.size() x hids.size(), row-major, NaN = not matchable. Modified in place.
  void update(std::span<const std::uint32_t> oids, std::span<const std::uint32_t> hids,
              std::vector<double>& distances, FrameEvents& out);

 private:
  MotmetricsCompat compat_;
  std::vector<std::int64_t> paired_;      // GT id -> hypothesis id last paired with it, -1 = none
  std::vector<std::int64_t> last_match_;  // GT id -> frame of its last MATCH/SWITCH, -1 = none
  std::int64_t frame_ = 0;                // frame id of this update
  std::vector<double> cost_;
  LinearSumAssignment lsa_;
};

}  // namespace scoretrack::eval
