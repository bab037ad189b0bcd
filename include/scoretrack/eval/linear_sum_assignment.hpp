#pragma once
// Rectangular min-cost assignment with the exact algorithm of scipy.optimize.linear_sum_assignment
// (shortest augmenting paths after Crouse 2016, same scan order and tie-breaking), so that equal-cost
// alternatives resolve as they do in the devkit.
#include <cstddef>
#include <utility>
#include <vector>

namespace scoretrack::eval {

class LinearSumAssignment {
 public:
  // cost: rows x cols, row-major, all finite. Returns (row, col) pairs sorted by row; min(rows, cols)
  // of them. Buffers are reused across calls.
  const std::vector<std::pair<int, int>>& solve(const std::vector<double>& cost, int rows, int cols);

 private:
  std::vector<double> transposed_, u_, v_, shortest_;
  std::vector<int> path_, col4row_, row4col_, remaining_;
  std::vector<char> sr_, sc_;
  std::vector<std::pair<int, int>> result_;
};

}  // namespace scoretrack::eval
