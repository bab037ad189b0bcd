#include "scoretrack/tracking/kalman/assignment_solver.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"

namespace scoretrack::tracking::kalman {
namespace {

void sort_by_detection(std::vector<Match>& m) {
  std::sort(m.begin(), m.end(), [](const Match& a, const Match& b) { return a.detection < b.detection; });
}

class GreedySolver final : public AssignmentSolver {
 public:
  std::vector<Match> solve(std::span<const Candidate> allowed) const override {
    std::vector<Candidate> order(allowed.begin(), allowed.end());
    std::sort(order.begin(), order.end(), [](const Candidate& a, const Candidate& b) {
      if (a.cost != b.cost) return a.cost < b.cost;
      if (a.detection != b.detection) return a.detection < b.detection;
      return a.track < b.track;
    });
    int max_det = -1, max_track = -1;
    for (const auto& c : order) {
      max_det = std::max(max_det, c.detection);
      max_track = std::max(max_track, c.track);
    }
    std::vector<char> det_used(static_cast<std::size_t>(max_det + 1)),
        track_used(static_cast<std::size_t>(max_track + 1));
    std::vector<Match> out;
    for (const auto& c : order) {
      auto& d = det_used[static_cast<std::size_t>(c.detection)];
      auto& t = track_used[static_cast<std::size_t>(c.track)];
      if (d || t) continue;
      d = t = 1;
      out.push_back({c.detection, c.track});
    }
    sort_by_detection(out);
    return out;
  }
};

class HungarianSolver final : public AssignmentSolver {
 public:
  std::vector<Match> solve(std::span<const Candidate> allowed) const override {
    // Nodes: detections then tracklets, renumbered densely; union-find splits the pairs into independent
    // components so each dense problem stays small.
    std::unordered_map<int, int> det_node, track_node;
    for (const auto& c : allowed) {
      det_node.try_emplace(c.detection, static_cast<int>(det_node.size()));
    }
    for (const auto& c : allowed) {
      track_node.try_emplace(c.track, static_cast<int>(det_node.size() + track_node.size()));
    }
    std::vector<int> parent(det_node.size() + track_node.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const auto& c : allowed) parent[find(det_node[c.detection])] = find(track_node[c.track]);
    std::unordered_map<int, std::vector<Candidate>> components;
    for (const auto& c : allowed) components[find(det_node[c.detection])].push_back(c);

    std::vector<Match> out;
    for (auto& [root, pairs] : components) {
      std::vector<int> dets, tracks;
      for (const auto& c : pairs) {
        dets.push_back(c.detection);
        tracks.push_back(c.track);
      }
      std::sort(dets.begin(), dets.end());
      dets.erase(std::unique(dets.begin(), dets.end()), dets.end());
      std::sort(tracks.begin(), tracks.end());
      tracks.erase(std::unique(tracks.begin(), tracks.end()), tracks.end());
      const int n = static_cast<int>(dets.size()), m = static_cast<int>(tracks.size());
      auto index = [](const std::vector<int>& v, int x) {
        return static_cast<int>(std::lower_bound(v.begin(), v.end(), x) - v.begin());
      };
      // A forbidden pair costs more than all allowed pairs together: the optimum first maximises the
      // number of allowed matches, then minimises their total cost.
      // (Costs are clamped at 0: 1 - IoU can round just below it.)
      double allowed_sum = 0;
      for (const auto& c : pairs) allowed_sum += std::max(c.cost, 0.0);
      const double forbidden = 2.0 * allowed_sum + 1.0;
      std::vector<double> cost(static_cast<std::size_t>(n) * m, forbidden);
      std::vector<char> ok(cost.size(), 0);
      for (const auto& c : pairs) {
        const auto k = static_cast<std::size_t>(index(dets, c.detection)) * m + index(tracks, c.track);
        cost[k] = std::min(cost[k], std::max(c.cost, 0.0));
        ok[k] = 1;
      }
      const auto row_to_col = solve_assignment(cost, n, m);
      for (int i = 0; i < n; ++i) {
        const int j = row_to_col[static_cast<std::size_t>(i)];
        if (j >= 0 && ok[static_cast<std::size_t>(i) * m + j]) out.push_back({dets[i], tracks[j]});
      }
    }
    sort_by_detection(out);
    return out;
  }
};

using SolverFactory = std::unique_ptr<AssignmentSolver> (*)();
template <typename Solver>
std::unique_ptr<AssignmentSolver> make() {
  return std::make_unique<Solver>();
}

constexpr std::pair<std::string_view, SolverFactory> kSolvers[] = {
    {"greedy", &make<GreedySolver>},
    {"hungarian", &make<HungarianSolver>},
};

}  // namespace

std::unique_ptr<AssignmentSolver> make_solver(std::string_view name) {
  for (const auto& [n, factory] : kSolvers) {
    if (n == name) return factory();
  }
  throw ConfigError(concat("unknown assignment solver \"", excerpt(name), "\""));
}

std::vector<std::string> solver_names() {
  std::vector<std::string> names;
  for (const auto& [n, unused] : kSolvers) names.emplace_back(n);
  return names;
}

}  // namespace scoretrack::tracking::kalman
