#include "scoretrack/eval/center_distance.hpp"

#include <array>
#include <utility>

namespace scoretrack::eval {
namespace {

constexpr std::array<std::pair<std::string_view, DistanceRounding>, 4> kNames{{
    {"openblas-avx2", DistanceRounding::openblas_avx2},
    {"openblas-avx512", DistanceRounding::openblas_avx512},
    {"reference-blas", DistanceRounding::reference_blas},
    {"exact", DistanceRounding::exact},
}};

}  // namespace

std::optional<DistanceRounding> parse_distance_rounding(std::string_view name) {
  for (const auto& [n, r] : kNames) {
    if (n == name) return r;
  }
  return std::nullopt;
}

std::string_view distance_rounding_name(DistanceRounding r) {
  for (const auto& [n, v] : kNames) {
    if (v == r) return n;
  }
  return "?";
}

ProductRounding product_rounding(DistanceRounding mode, std::size_t n, std::size_t m, std::size_t i,
                                 std::size_t j) {
  switch (mode) {
    case DistanceRounding::exact:
      return ProductRounding::hypot;
    case DistanceRounding::reference_blas:
      // netlib ddot, dgemv and dgemm add the two rounded products in order (built without FMA).
      return ProductRounding::plain;
    case DistanceRounding::openblas_avx2:
      // ddot's scalar tail (n < 16) is compiled without FMA; the dgemv kernels start from the y term and
      // fuse the x term; the dgemm micro-kernel accumulates k = 0 (x) then fuses k = 1 (y).
      if (n == 1 && m == 1) return ProductRounding::plain;
      if (n == 1 || m == 1) return ProductRounding::x_exact;
      return ProductRounding::y_exact;
    case DistanceRounding::openblas_avx512:
      // The SkylakeX build compiles ddot's scalar tail with FMA contraction (-march=skylake-avx512).
      if (n == 1 && m == 1) return ProductRounding::y_exact;
      if (n == 1 || m == 1) return ProductRounding::x_exact;
      // Measured against numpy + OpenBLAS 0.3.21 (SkylakeX and Cooperlake kernels alike; numpy's
      // row-major call makes the predictions OpenBLAS's M): with more than 192 predictions, the 4
      // columns after the last multiple of 8 (when m mod 8 >= 4) come out as two rounded products and an
      // add in the GT rows of whole blocks of 12 (i < 12 floor(n / 12)). Which path of OpenBLAS's
      // blocking does this was not traced.
      if (m > 192 && m % 8 >= 4 && i < n - n % 12) {
        const std::size_t tile = m - m % 8;
        if (j >= tile && j < tile + 4) return ProductRounding::plain;
      }
      return ProductRounding::y_exact;
  }
  return ProductRounding::y_exact;
}

}  // namespace scoretrack::eval
