// The devkit's centre distance (scikit-learn over numpy + OpenBLAS), expected values printed by numpy 1.24
// with OpenBLAS 0.3.21 on this machine kind: sklearn's formula applied to the whole G x P matrix.
#include "scoretrack/eval/center_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace scoretrack::eval {
namespace {

struct Case {
  std::vector<std::pair<double, double>> gt, pred;
  std::size_t i, j;
  double expected;  // numpy's value, written as a hex literal to keep every bit
};

double distance_of(const Case& c) {
  const auto [gx, gy] = c.gt[c.i];
  const auto [px, py] = c.pred[c.j];
  return center_distance(
      gx, gy, squared_norm(gx, gy), px, py, squared_norm(px, py),
      product_rounding(DistanceRounding::openblas_avx2, c.gt.size(), c.pred.size(), c.i, c.j));
}

TEST(CenterDistance, ReproducesNumpyOpenBlasBitForBitForEveryMatrixShape) {
  const Case cases[] = {
      // 1 x 1 (plain dot product)
      {{{582.854, 1398.411}}, {{582.8539489692923, 1398.410970203049}}, 0, 0, 0x1.bb67ae8584caap-15},
      // 1 x m and n x 1 (gemv)
      {{{1507.966, 2458.01}},
       {{1507.966, 2458.01},
        {1507.9659329434176, 2458.009807965941},
        {1507.965953240244, 2458.0098806797523}},
       0,
       1,
       0x1.a887293fd6f34p-13},
      {{{448.366, 1188.883}, {839.207, 2159.495}, {1931.976, 1500.747}},
       {{448.3660421210644, 1188.8829253848003}},
       0,
       0,
       0x1.645640568c1c3p-14},
      // n x m (gemm)
      {{{629.417, 1677.486}, {615.967, 1274.888}, {2029.827, 2268.335}},
       {{615.966977831206, 1274.8878715083429}, {615.9669809441743, 1274.8878560302683}},
       1,
       1,
       0x1.3142b30a929abp-13},
  };
  for (const Case& c : cases) EXPECT_EQ(distance_of(c), c.expected) << c.gt.size() << "x" << c.pred.size();
}

TEST(CenterDistance, CoincidentCentresCanBeAFewMicrometresApartAsInTheDevkit) {
  // Identical boxes: the direct formula says 0; numpy + OpenBLAS say 2^-15 m for this one.
  const Case c{
      {{1820.288, 420.27}, {374.911, 2160.958}, {1593.34, 979.161}}, {{1593.34, 979.161}}, 2, 0, 0x1.0p-15};
  EXPECT_EQ(distance_of(c), c.expected);
  EXPECT_EQ(std::hypot(1593.34 - 1593.34, 979.161 - 979.161), 0.0);
}

TEST(CenterDistance, AgreesWithTheDirectFormulaAwayFromCancellation) {
  const double gx = 1200.5, gy = 830.25, px = 1201.75, py = 829.0;
  const double direct = std::hypot(gx - px, gy - py);
  for (auto k :
       {ProductRounding::plain, ProductRounding::x_exact, ProductRounding::y_exact, ProductRounding::hypot}) {
    EXPECT_NEAR(center_distance(gx, gy, squared_norm(gx, gy), px, py, squared_norm(px, py), k), direct, 1e-7);
  }
}

TEST(CenterDistance, EachRoundingModeRoundsTheProductAsItsBlasDoes) {
  using enum DistanceRounding;
  using R = ProductRounding;
  EXPECT_EQ(product_rounding(openblas_avx2, 1, 1, 0, 0), R::plain);
  EXPECT_EQ(product_rounding(openblas_avx512, 1, 1, 0, 0), R::y_exact);
  for (auto mode : {openblas_avx2, openblas_avx512}) {
    EXPECT_EQ(product_rounding(mode, 1, 5, 0, 3), R::x_exact);
    EXPECT_EQ(product_rounding(mode, 5, 1, 0, 0), R::x_exact);
    EXPECT_EQ(product_rounding(mode, 12, 196, 0, 192), mode == openblas_avx2 ? R::y_exact : R::plain);
  }
  // The AVX-512 dgemm's plain columns: only past 192 predictions, from 12 GT rows, 4 wide...
  EXPECT_EQ(product_rounding(openblas_avx512, 12, 196, 0, 191), R::y_exact);
  EXPECT_EQ(product_rounding(openblas_avx512, 12, 196, 0, 195), R::plain);
  EXPECT_EQ(product_rounding(openblas_avx512, 11, 196, 0, 192), R::y_exact);
  EXPECT_EQ(product_rounding(openblas_avx512, 12, 188, 0, 184), R::y_exact);
  EXPECT_EQ(product_rounding(openblas_avx512, 12, 503, 0, 499), R::plain);
  EXPECT_EQ(product_rounding(openblas_avx512, 12, 503, 0, 500), R::y_exact);
  // ...and only in the GT rows of whole blocks of 12.
  EXPECT_EQ(product_rounding(openblas_avx512, 30, 500, 23, 496), R::plain);
  EXPECT_EQ(product_rounding(openblas_avx512, 30, 500, 24, 496), R::y_exact);
  EXPECT_EQ(product_rounding(reference_blas, 40, 40, 0, 7), R::plain);
  EXPECT_EQ(product_rounding(exact, 1, 1, 0, 0), R::hypot);
  for (auto mode : {openblas_avx2, openblas_avx512, reference_blas, exact})
    EXPECT_EQ(parse_distance_rounding(distance_rounding_name(mode)), mode);
  EXPECT_FALSE(parse_distance_rounding("openblas"));
}

}  // namespace
}  // namespace scoretrack::eval
