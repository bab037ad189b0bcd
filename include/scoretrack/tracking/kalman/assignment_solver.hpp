#pragma once
// Assignment over a sparse set of allowed (detection, tracklet) pairs. A new solver is a new class
// registered by name in assignment_solver.cpp.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scoretrack/tracking/association.hpp"

namespace scoretrack::tracking::kalman {

struct Candidate {
  int detection = 0;
  int track = 0;
  double cost = 0;
};

class AssignmentSolver {
 public:
  virtual ~AssignmentSolver() = default;
  // Each detection and each tracklet in at most one match; matches sorted by detection.
  virtual std::vector<Match> solve(std::span<const Candidate> allowed) const = 0;
};

// "greedy": pairs by ascending cost (ties: lower detection, then lower tracklet index), each taken when
// both ends are free. "hungarian": the largest number of matches and among those the smallest total
// cost, solved per connected component of the allowed pairs (tracking::solve_assignment on each).
std::unique_ptr<AssignmentSolver> make_solver(std::string_view name);
std::vector<std::string> solver_names();

}  // namespace scoretrack::tracking::kalman
