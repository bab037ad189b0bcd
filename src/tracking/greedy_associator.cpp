#include "scoretrack/tracking/association.hpp"

namespace scoretrack::tracking {

std::vector<Match> GreedyAssociator::associate(const AssociationProblem& p) {
  std::vector<Match> matches;
  const int n = static_cast<int>(p.detections.size());
  const int m = static_cast<int>(p.tracks.size());
  if (n == 0 || m == 0) return matches;
  taken_.assign(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < n; ++i) {
    const Point2f d = p.detections[static_cast<std::size_t>(i)];
    int best = -1;
    float best_dist = 0;
    for (int j = 0; j < m; ++j) {
      if (taken_[static_cast<std::size_t>(j)]) continue;
      const float dist = center_distance(p.tracks[static_cast<std::size_t>(j)], d);
      // Strict '<' keeps the first index on ties, as numpy's argmin does.
      if (dist <= p.gate && (best < 0 || dist < best_dist)) {
        best = j;
        best_dist = dist;
      }
    }
    if (best >= 0) {
      taken_[static_cast<std::size_t>(best)] = 1;
      matches.push_back({i, best});
    }
  }
  return matches;
}

std::unique_ptr<Associator> make_associator(AssociationMethod method) {
  if (method == AssociationMethod::hungarian) return std::make_unique<HungarianAssociator>();
  return std::make_unique<GreedyAssociator>();
}

}  // namespace scoretrack::tracking
