#include "scoretrack/eval/linear_sum_assignment.hpp"

#include <algorithm>
#include <limits>

#include "scoretrack/core/error.hpp"

namespace scoretrack::eval {

const std::vector<std::pair<int, int>>& LinearSumAssignment::solve(const std::vector<double>& cost_in, int nr,
                                                                   int nc) {
  result_.clear();
  if (nr == 0 || nc == 0) return result_;
  // Tall matrices are transposed, as scipy does.
  const bool transpose = nc < nr;
  const double* cost = cost_in.data();
  if (transpose) {
    transposed_.resize(static_cast<std::size_t>(nr) * nc);
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < nc; ++j)
        transposed_[static_cast<std::size_t>(j) * nr + i] = cost_in[static_cast<std::size_t>(i) * nc + j];
    std::swap(nr, nc);
    cost = transposed_.data();
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  u_.assign(nr, 0.0);
  v_.assign(nc, 0.0);
  shortest_.assign(nc, kInf);
  path_.assign(nc, -1);
  col4row_.assign(nr, -1);
  row4col_.assign(nc, -1);
  sr_.assign(nr, 0);
  sc_.assign(nc, 0);
  remaining_.resize(nc);

  for (int cur_row = 0; cur_row < nr; ++cur_row) {
    // Shortest augmenting path from cur_row.
    double min_val = 0.0;
    int num_remaining = nc;
    // Reverse order: a constant cost matrix yields the identity (scipy #11602).
    for (int it = 0; it < nc; ++it) remaining_[it] = nc - it - 1;
    std::fill(sr_.begin(), sr_.end(), 0);
    std::fill(sc_.begin(), sc_.end(), 0);
    std::fill(shortest_.begin(), shortest_.end(), kInf);
    int sink = -1;
    int i = cur_row;
    while (sink == -1) {
      int index = -1;
      double lowest = kInf;
      sr_[i] = 1;
      for (int it = 0; it < num_remaining; ++it) {
        const int j = remaining_[it];
        const double r = min_val + cost[static_cast<std::size_t>(i) * nc + j] - u_[i] - v_[j];
        if (r < shortest_[j]) {
          path_[j] = i;
          shortest_[j] = r;
        }
        if (shortest_[j] < lowest || (shortest_[j] == lowest && row4col_[j] == -1)) {
          lowest = shortest_[j];
          index = it;
        }
      }
      min_val = lowest;
      if (min_val == kInf) throw Error("linear sum assignment: infeasible cost matrix");
      const int j = remaining_[index];
      if (row4col_[j] == -1) {
        sink = j;
      } else {
        i = row4col_[j];
      }
      sc_[j] = 1;
      remaining_[index] = remaining_[--num_remaining];
    }
    // Dual update.
    u_[cur_row] += min_val;
    for (int r = 0; r < nr; ++r) {
      if (sr_[r] && r != cur_row) u_[r] += min_val - shortest_[col4row_[r]];
    }
    for (int c = 0; c < nc; ++c) {
      if (sc_[c]) v_[c] -= min_val - shortest_[c];
    }
    // Augment.
    int j = sink;
    while (true) {
      const int r = path_[j];
      row4col_[j] = r;
      std::swap(col4row_[r], j);
      if (r == cur_row) break;
    }
  }
  result_.reserve(nr);
  if (transpose) {
    // Original rows are our columns: report them sorted by original row.
    for (int c = 0; c < nr; ++c) result_.emplace_back(col4row_[c], c);
    std::sort(result_.begin(), result_.end());
  } else {
    for (int r = 0; r < nr; ++r) result_.emplace_back(r, col4row_[r]);
  }
  return result_;
}

}  // namespace scoretrack::eval
