#pragma once
// Association of one class's detections with its tracklets in two stages (ByteTrack, Poly-MOT):
// detections scoring at least `high_score` are matched first against every tracklet; the others are then
// matched against the tracklets still unmatched. The cost and the solver are the caller's.
#include <optional>
#include <span>
#include <vector>

#include "scoretrack/tracking/kalman/assignment_solver.hpp"
#include "scoretrack/tracking/kalman/association_cost.hpp"

namespace scoretrack::tracking::kalman {

struct AssociationSettings {
  const AssociationCost& cost;
  const AssignmentSolver& solver;
  double gate = 0;                   // allowed when cost <= gate
  double search_radius = 0;          // pairs with centres farther apart are never scored
  std::optional<double> high_score;  // nullopt: a single stage over all detections
};

struct AssociationResult {
  std::vector<Match> matches;            // sorted by detection
  std::vector<int> unmatched_confident;  // unmatched detections of the first stage, ascending
  std::vector<int> unmatched_rest;       // unmatched detections of the second stage, ascending
  std::vector<int> unmatched_tracks;     // ascending
};

AssociationResult associate(std::span<const TrackView> tracks, std::span<const DetectionView> detections,
                            const AssociationSettings& settings);

}  // namespace scoretrack::tracking::kalman
