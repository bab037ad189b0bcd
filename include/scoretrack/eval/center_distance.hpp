#pragma once
// The devkit's centre distance is scikit-learn's euclidean_distances(gt, pred):
// sqrt(max(0, -2 g.p + |g|^2 + |p|^2)), not sqrt(dx^2 + dy^2). At nuScenes map coordinates (10^3 m) its
// cancellation leaves up to ~5e-5 m on coincident centres, which shows in the MOTP of near-perfect
// submissions. numpy hands g.p to BLAS, so the rounding depends on the BLAS kernel numpy picks for the
// matrix shape; this reproduces OpenBLAS (what numpy's wheels ship): fused multiply-adds, in the order
// of its gemm and gemv kernels, and a plain dot product for a 1x1 result. Checked bit for bit against
// numpy 1.24 + OpenBLAS 0.3.21 on 65,000 random pairs of every shape (tests/eval/test_center_distance.cpp).
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace scoretrack::eval {

// numpy's einsum("ij,ij->i"): no fused multiply-add (the build uses -ffp-contract=off).
inline double squared_norm(double x, double y) {
  return x * x + y * y;
}

enum class ProductKernel { dot, gemv, gemm };

// The kernel numpy + OpenBLAS use for the (n x 2) . (2 x m) product.
constexpr ProductKernel product_kernel(std::size_t n, std::size_t m) {
  if (n == 1 && m == 1) return ProductKernel::dot;
  if (n == 1 || m == 1) return ProductKernel::gemv;
  return ProductKernel::gemm;
}

// gg = squared_norm(gx, gy), pp = squared_norm(px, py).
inline double center_distance(double gx, double gy, double gg, double px, double py, double pp,
                              ProductKernel kernel) {
  double dot;
  switch (kernel) {
    case ProductKernel::dot:
      dot = gx * px + gy * py;
      break;
    case ProductKernel::gemv:
      dot = std::fma(gx, px, gy * py);
      break;
    default:
      dot = std::fma(gy, py, gx * px);
      break;
  }
  double d2 = -2.0 * dot;
  d2 += gg;
  d2 += pp;
  return std::sqrt(std::max(d2, 0.0));
}

}  // namespace scoretrack::eval
