#pragma once
// One sequence of one class as TrackEval's metrics receive it (its `data` dict after preprocessing): per
// timestep the GT and tracker ids, relabelled 0..n-1 within the sequence, and the GT x tracker
// similarity matrix.
#include <cstdint>
#include <vector>

namespace scoretrack::eval {

struct SequenceFrame {
  std::vector<std::uint32_t> gt_ids;
  std::vector<std::uint32_t> tracker_ids;
  std::vector<double> similarity;  // gt_ids.size() x tracker_ids.size(), row-major, in [0, 1]
};

struct Sequence {
  std::uint32_t num_gt_ids = 0;
  std::uint32_t num_tracker_ids = 0;
  std::vector<SequenceFrame> frames;

  std::size_t num_gt_dets() const;
  std::size_t num_tracker_dets() const;
};

}  // namespace scoretrack::eval
