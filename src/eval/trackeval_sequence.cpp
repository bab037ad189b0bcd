#include "scoretrack/eval/trackeval_sequence.hpp"

namespace scoretrack::eval {

std::size_t Sequence::num_gt_dets() const {
  std::size_t n = 0;
  for (const auto& f : frames) n += f.gt_ids.size();
  return n;
}

std::size_t Sequence::num_tracker_dets() const {
  std::size_t n = 0;
  for (const auto& f : frames) n += f.tracker_ids.size();
  return n;
}

}  // namespace scoretrack::eval
