#include "scoretrack/persist/map_purity.hpp"

namespace scoretrack::persist {

PurityCounts& PurityCounts::operator+=(const PurityCounts& o) {
  true_objects += o.true_objects;
  map_objects += o.map_objects;
  attributed += o.attributed;
  exactly_one += o.exactly_one;
  duplicates += o.duplicates;
  false_positives += o.false_positives;
  missing += o.missing;
  return *this;
}

void PurityCounter::add_frame(const FrameAssociations& frame,
                              const std::vector<std::ptrdiff_t>& detection_of) {
  for (const Association& a : frame.associations) {
    const std::ptrdiff_t truth = detection_of.at(a.detection);
    ++votes_[a.object][truth];
    if (truth >= 0) detected_[truth] = true;
  }
  // A merged record's detections now belong to the record that absorbed it.
  for (const Merge& m : frame.merges) {
    auto it = votes_.find(m.absorbed);
    if (it == votes_.end()) continue;
    auto& into = votes_[m.into];
    for (const auto& [truth, n] : it->second) into[truth] += n;
    votes_.erase(m.absorbed);
  }
}

PurityCounts PurityCounter::finish(const std::vector<std::uint32_t>& live) const {
  PurityCounts c;
  c.true_objects = detected_.size();
  c.map_objects = live.size();
  std::map<std::ptrdiff_t, std::size_t> per_truth;
  for (const std::uint32_t id : live) {
    const auto it = votes_.find(id);
    if (it == votes_.end()) continue;  // never associated in this run (cannot happen for a fresh map)
    // The majority; a true object wins a tie against false positives, the smaller index among true objects.
    std::ptrdiff_t best = -1;
    std::size_t best_n = 0;
    for (const auto& [truth, n] : it->second) {
      if (n > best_n || (n == best_n && best < 0 && truth >= 0)) best = truth, best_n = n;
    }
    if (best < 0) {
      ++c.false_positives;
    } else {
      ++c.attributed;
      ++per_truth[best];
    }
  }
  for (const auto& [truth, detected] : detected_) {
    const auto it = per_truth.find(truth);
    const std::size_t n = it == per_truth.end() ? 0 : it->second;
    if (n == 0) ++c.missing;
    if (n == 1) ++c.exactly_one;
    if (n > 1) c.duplicates += n - 1;
  }
  return c;
}

}  // namespace scoretrack::persist
