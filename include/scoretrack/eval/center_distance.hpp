#pragma once
// The devkit's centre distance is scikit-learn's euclidean_distances(gt, pred):
// sqrt(max(0, -2 g.p + |g|^2 + |p|^2)), not sqrt(dx^2 + dy^2). At nuScenes map coordinates (10^3 m) its
// cancellation leaves up to ~5e-5 m on coincident centres, which shows in the MOTP of near-perfect
// submissions. The norms come from numpy's einsum (no fused multiply-add); g.p is numpy's matmul of the
// (n x 2) and (2 x m) arrays, which numpy hands to BLAS (ddot for 1 x 1, dgemv for 1 x m and n x 1, dgemm
// otherwise). The rounding of that two-term product is all that differs between BLAS builds and kernels:
// the exact product of one coordinate may enter a fused multiply-add with the other's rounded product,
// or both products are rounded and added. DistanceRounding selects whose rounding is reproduced; each
// mode is checked bit for bit against numpy running on that BLAS (scripts/test_distance_rounding.sh).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string_view>

namespace scoretrack::eval {

enum class DistanceRounding {
  openblas_avx2,    // OpenBLAS with its Haswell kernels (AVX2 CPUs, and Zen as OpenBLAS 0.3.21 treats it)
  openblas_avx512,  // OpenBLAS with its SkylakeX / Cooperlake kernels (AVX-512 CPUs)
  reference_blas,   // netlib reference BLAS (Debian's libblas3), no fused multiply-add
  exact,            // hypot(dx, dy): the distance without the formula's cancellation
};

std::optional<DistanceRounding> parse_distance_rounding(std::string_view name);
std::string_view distance_rounding_name(DistanceRounding r);

// numpy's einsum("ij,ij->i"): no fused multiply-add (the build uses -ffp-contract=off).
inline double squared_norm(double x, double y) {
  return x * x + y * y;
}

// How g.p = gx*px + gy*py is rounded.
enum class ProductRounding {
  plain,    // both products rounded, then added
  x_exact,  // fma(gx, px, gy*py)
  y_exact,  // fma(gy, py, gx*px)
  hypot,    // not the product formula: hypot(gx - px, gy - py)
};

// The rounding of entry (i, j) of the n x m product under `mode`. It depends on the shape (which BLAS
// routine numpy calls) and, for OpenBLAS's AVX-512 dgemm, on the entry (see center_distance.cpp).
ProductRounding product_rounding(DistanceRounding mode, std::size_t n, std::size_t m, std::size_t i,
                                 std::size_t j);

// gg = squared_norm(gx, gy), pp = squared_norm(px, py).
inline double center_distance(double gx, double gy, double gg, double px, double py, double pp,
                              ProductRounding rounding) {
  double dot;
  switch (rounding) {
    case ProductRounding::plain:
      dot = gx * px + gy * py;
      break;
    case ProductRounding::x_exact:
      dot = std::fma(gx, px, gy * py);
      break;
    case ProductRounding::y_exact:
      dot = std::fma(gy, py, gx * px);
      break;
    default:
      return std::hypot(gx - px, gy - py);
  }
  double d2 = -2.0 * dot;
  d2 += gg;
  d2 += pp;
  return std::sqrt(std::max(d2, 0.0));
}

}  // namespace scoretrack::eval
