#include <algorithm>
#include <limits>

#include "scoretrack/tracking/association.hpp"

namespace scoretrack::tracking {

std::vector<int> solve_assignment(std::span<const double> cost, int rows, int cols) {
  // Shortest augmenting paths with potentials (Kuhn-Munkres in O(n^2 m)); works on n <= m, so a tall
  // matrix is solved transposed.
  const bool transposed = rows > cols;
  const int n = transposed ? cols : rows;
  const int m = transposed ? rows : cols;
  auto at = [&](int i, int j) -> double {  // 1-based i in [1, n], j in [1, m]
    return transposed ? cost[static_cast<std::size_t>(j - 1) * cols + (i - 1)]
                      : cost[static_cast<std::size_t>(i - 1) * cols + (j - 1)];
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), minv(m + 1);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  std::vector<char> used(m + 1);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = at(i0, j) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(static_cast<std::size_t>(rows), -1);
  for (int j = 1; j <= m; ++j) {
    if (p[j] == 0) continue;
    if (transposed)
      row_to_col[static_cast<std::size_t>(j - 1)] = p[j] - 1;
    else
      row_to_col[static_cast<std::size_t>(p[j] - 1)] = j - 1;
  }
  return row_to_col;
}

std::vector<Match> HungarianAssociator::associate(const AssociationProblem& p) {
  std::vector<Match> matches;
  const int n = static_cast<int>(p.detections.size());
  const int m = static_cast<int>(p.tracks.size());
  if (n == 0 || m == 0) return matches;
  std::vector<double> cost(static_cast<std::size_t>(n) * m);
  double allowed_sum = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const float d =
          center_distance(p.tracks[static_cast<std::size_t>(j)], p.detections[static_cast<std::size_t>(i)]);
      const bool allowed = d <= p.gate;
      cost[static_cast<std::size_t>(i) * m + j] = allowed ? d : -1.0;
      if (allowed) allowed_sum += d;
    }
  }
  // A forbidden pair costs more than all allowed pairs together, so the optimum first maximises the
  // number of allowed matches and then minimises their total distance; forbidden pairs are dropped.
  const double forbidden = 2.0 * allowed_sum + 1.0;
  for (double& c : cost) {
    if (c < 0) c = forbidden;
  }
  const auto row_to_col = solve_assignment(cost, n, m);
  for (int i = 0; i < n; ++i) {
    const int j = row_to_col[static_cast<std::size_t>(i)];
    if (j >= 0 && cost[static_cast<std::size_t>(i) * m + j] < forbidden) matches.push_back({i, j});
  }
  return matches;
}

}  // namespace scoretrack::tracking
