#include "scoretrack/tracking/kalman/two_stage_association.hpp"

#include <algorithm>

#include "scoretrack/tracking/kalman/neighbour_grid.hpp"

namespace scoretrack::tracking::kalman {
namespace {

// Matches detections `dets` against tracklets `free_tracks` (indices into the full lists).
std::vector<Match> stage(std::span<const TrackView> tracks, std::span<const DetectionView> detections,
                         const std::vector<int>& dets, const std::vector<int>& free_tracks,
                         const AssociationSettings& s) {
  if (dets.empty() || free_tracks.empty()) return {};
  std::vector<Eigen::Vector2d> centres;
  centres.reserve(free_tracks.size());
  for (int j : free_tracks) centres.push_back(tracks[static_cast<std::size_t>(j)].box.centre);
  const NeighbourGrid grid(centres, s.search_radius);
  std::vector<Candidate> allowed;
  for (int i : dets) {
    const DetectionView& d = detections[static_cast<std::size_t>(i)];
    for (int k : grid.within(d.box.centre)) {
      const int j = free_tracks[static_cast<std::size_t>(k)];
      const double c = s.cost.cost(tracks[static_cast<std::size_t>(j)], d);
      if (c <= s.gate) allowed.push_back({i, j, c});
    }
  }
  return s.solver.solve(allowed);
}

}  // namespace

AssociationResult associate(std::span<const TrackView> tracks, std::span<const DetectionView> detections,
                            const AssociationSettings& s) {
  std::vector<int> confident, rest;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    (!s.high_score || detections[i].score >= *s.high_score ? confident : rest).push_back(static_cast<int>(i));
  }
  std::vector<int> all_tracks(tracks.size());
  for (std::size_t j = 0; j < tracks.size(); ++j) all_tracks[j] = static_cast<int>(j);

  AssociationResult r;
  std::vector<char> track_used(tracks.size(), 0), det_used(detections.size(), 0);
  auto take = [&](const std::vector<Match>& ms) {
    for (const Match& m : ms) {
      track_used[static_cast<std::size_t>(m.track)] = det_used[static_cast<std::size_t>(m.detection)] = 1;
      r.matches.push_back(m);
    }
  };
  take(stage(tracks, detections, confident, all_tracks, s));
  std::vector<int> free_tracks;
  for (int j : all_tracks) {
    if (!track_used[static_cast<std::size_t>(j)]) free_tracks.push_back(j);
  }
  take(stage(tracks, detections, rest, free_tracks, s));

  std::sort(r.matches.begin(), r.matches.end(),
            [](const Match& a, const Match& b) { return a.detection < b.detection; });
  for (int i : confident) {
    if (!det_used[static_cast<std::size_t>(i)]) r.unmatched_confident.push_back(i);
  }
  for (int i : rest) {
    if (!det_used[static_cast<std::size_t>(i)]) r.unmatched_rest.push_back(i);
  }
  for (int j : all_tracks) {
    if (!track_used[static_cast<std::size_t>(j)]) r.unmatched_tracks.push_back(j);
  }
  return r;
}

}  // namespace scoretrack::tracking::kalman
