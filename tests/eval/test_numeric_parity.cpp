// The numpy / Python details the devkit's numbers depend on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "scoretrack/eval/linear_sum_assignment.hpp"
#include "scoretrack/eval/numpy_compat.hpp"
#include "scoretrack/eval/python_json.hpp"

namespace scoretrack::eval {
namespace {

TEST(NumericParity, RoundedRecallGridLiesJustBelowFourThirteenths) {
  auto grid = numpy::linspace(0.1, 1.0, 40);
  EXPECT_EQ(grid.front(), 0.1);
  EXPECT_EQ(grid.back(), 1.0);
  // Grid point 9 is 0.307692307692 after round(12): 3e-13 below 4/13.
  const double x = numpy::round(grid[9], 12);
  EXPECT_EQ(x, 0.307692307692);
  EXPECT_LT(x, 4.0 / 13);
}

TEST(NumericParity, InterpClampsLeftAndUsesRightValuePastTheEnd) {
  const std::vector<double> xp = {0.125, 0.25, 0.375}, fp = {0.9, 0.8, 0.6};
  EXPECT_EQ(numpy::interp(0.1, xp, fp, 0.0), 0.9);
  EXPECT_EQ(numpy::interp(0.25, xp, fp, 0.0), 0.8);
  EXPECT_EQ(numpy::interp(0.375, xp, fp, 0.0), 0.6);
  EXPECT_EQ(numpy::interp(0.4, xp, fp, 0.0), 0.0);
  EXPECT_NEAR(numpy::interp(0.3125, xp, fp, 0.0), 0.7, 1e-15);
}

TEST(NumericParity, MeanUsesNumpyPairwiseSummation) {
  EXPECT_EQ(numpy::mean(std::vector<double>{0.5, 0.3, 0.4}), 0.4000000000000001);
  // 8 accumulators ((a0+a1)+(a2+a3))+...: 0 here, where a left-to-right sum gives 1.
  EXPECT_EQ(numpy::sum(std::vector<double>{1e100, 1, -1e100, 1, 0, 0, 0, 0}), 0.0);
  EXPECT_EQ(numpy::sum(std::vector<double>{1e100, 1, -1e100, 1}), 1.0);  // short arrays: left to right
  EXPECT_EQ(numpy::nanmean(std::vector<double>{1.0, std::nan(""), 2.0}), 1.5);
  EXPECT_TRUE(std::isnan(numpy::nanmean(std::vector<double>{std::nan("")})));
  EXPECT_EQ(numpy::nansum(std::vector<double>{std::nan("")}), 0.0);
}

TEST(NumericParity, PythonFloatReprForms) {
  EXPECT_EQ(python_float(4.0), "4.0");
  EXPECT_EQ(python_float(0.1), "0.1");
  EXPECT_EQ(python_float(1e-05), "1e-05");
  EXPECT_EQ(python_float(0.0001), "0.0001");
  EXPECT_EQ(python_float(1e16), "1e+16");
  EXPECT_EQ(python_float(1234567890123456.0), "1234567890123456.0");
  EXPECT_EQ(python_float(0.31999999999112333), "0.31999999999112333");
  EXPECT_EQ(python_float(-2.5), "-2.5");
  EXPECT_EQ(python_float(0.0), "0.0");
  EXPECT_EQ(python_float(1.5e-07), "1.5e-07");
  EXPECT_EQ(python_float(std::numeric_limits<double>::quiet_NaN()), "NaN");
  EXPECT_EQ(python_float(14556.714285714286), "14556.714285714286");
}

TEST(NumericParity, AssignmentIsMinimalAndIdentityOnConstantCosts) {
  LinearSumAssignment lsa;
  const auto& a = lsa.solve({1, 1, 1, 1}, 2, 2);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], std::make_pair(0, 0));
  EXPECT_EQ(a[1], std::make_pair(1, 1));
  // 3 x 2 (tall): transposed internally, reported sorted by row.
  const auto& b = lsa.solve({5, 1, 1, 5, 0.5, 0.6}, 3, 2);
  ASSERT_EQ(b.size(), 2u);
  double total = 0;
  const std::vector<double> c = {5, 1, 1, 5, 0.5, 0.6};
  for (auto [r, col] : b) total += c[r * 2 + col];
  EXPECT_DOUBLE_EQ(total, 1.5);
  EXPECT_LT(b[0].first, b[1].first);
}

}  // namespace
}  // namespace scoretrack::eval
