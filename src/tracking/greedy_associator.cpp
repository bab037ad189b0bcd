#include <algorithm>

#include "scoretrack/tracking/association.hpp"

namespace scoretrack::tracking {
namespace {

std::int64_t cell_key(std::int64_t ix, std::int64_t iy) {
  return ix * (std::int64_t{1} << 32) + iy;
}

// The tracklet a detection takes: the smallest allowed distance, then the lowest index (numpy's argmin).
struct Nearest {
  int track = -1;
  float dist = 0;
  void offer(int j, float d, float gate) {
    if (d <= gate && (track < 0 || d < dist || (d == dist && j < track))) {
      track = j;
      dist = d;
    }
  }
};

}  // namespace

std::vector<Match> GreedyAssociator::associate_with_grid(const AssociationProblem& p) {
  std::vector<Match> matches;
  const int m = static_cast<int>(p.tracks.size());
  // Slightly larger than the gate: a pair within the gate in float32 is always in neighbouring cells.
  const double cell = static_cast<double>(p.gate) * 1.001 + 1e-4;
  auto index_of = [&](float v) {
    return static_cast<std::int64_t>(std::floor(static_cast<double>(v) / cell));
  };
  cells_.clear();
  for (int j = 0; j < m; ++j) {
    const Point2f t = p.tracks[static_cast<std::size_t>(j)];
    cells_.emplace_back(cell_key(index_of(t.x), index_of(t.y)), j);
  }
  std::sort(cells_.begin(), cells_.end());
  taken_.assign(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < static_cast<int>(p.detections.size()); ++i) {
    const Point2f d = p.detections[static_cast<std::size_t>(i)];
    const std::int64_t cx = index_of(d.x), cy = index_of(d.y);
    Nearest best;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t key = cell_key(cx + dx, cy + dy);
        auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(key, -1));
        for (; it != cells_.end() && it->first == key; ++it) {
          const int j = it->second;
          if (taken_[static_cast<std::size_t>(j)]) continue;
          best.offer(j, center_distance(p.tracks[static_cast<std::size_t>(j)], d), p.gate);
        }
      }
    }
    if (best.track >= 0) {
      taken_[static_cast<std::size_t>(best.track)] = 1;
      matches.push_back({i, best.track});
    }
  }
  return matches;
}

std::vector<Match> GreedyAssociator::associate(const AssociationProblem& p) {
  std::vector<Match> matches;
  const int n = static_cast<int>(p.detections.size());
  const int m = static_cast<int>(p.tracks.size());
  if (n == 0 || m == 0) return matches;
  if (static_cast<std::size_t>(n) * static_cast<std::size_t>(m) >= min_pairs_for_grid_)
    return associate_with_grid(p);
  taken_.assign(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < n; ++i) {
    const Point2f d = p.detections[static_cast<std::size_t>(i)];
    Nearest best;
    for (int j = 0; j < m; ++j) {
      if (!taken_[static_cast<std::size_t>(j)])
        best.offer(j, center_distance(p.tracks[static_cast<std::size_t>(j)], d), p.gate);
    }
    if (best.track >= 0) {
      taken_[static_cast<std::size_t>(best.track)] = 1;
      matches.push_back({i, best.track});
    }
  }
  return matches;
}

}  // namespace scoretrack::tracking
