#include "scoretrack/eval/numpy_compat.hpp"

#include <cmath>
#include <limits>

namespace scoretrack::eval::numpy {
namespace {

constexpr std::size_t kBlock = 128;  // numpy's PW_BLOCKSIZE

double pairwise(const double* a, std::size_t n) {
  if (n < 8) {
    double res = 0.0;
    for (std::size_t i = 0; i < n; ++i) res += a[i];
    return res;
  }
  if (n <= kBlock) {
    double r[8];
    for (int k = 0; k < 8; ++k) r[k] = a[k];
    std::size_t i = 8;
    for (; i < n - (n % 8); i += 8) {
      for (int k = 0; k < 8; ++k) r[k] += a[i + k];
    }
    double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) res += a[i];
    return res;
  }
  std::size_t n2 = n / 2;
  n2 -= n2 % 8;
  return pairwise(a, n2) + pairwise(a + n2, n - n2);
}

}  // namespace

double sum(std::span<const double> a) {
  return 0.0 + pairwise(a.data(), a.size());
}

double mean(std::span<const double> a) {
  if (a.empty()) return std::numeric_limits<double>::quiet_NaN();
  return sum(a) / static_cast<double>(a.size());
}

double nansum(std::span<const double> a) {
  std::vector<double> v(a.begin(), a.end());
  for (double& x : v)
    if (std::isnan(x)) x = 0.0;
  return sum(v);
}

double nanmean(std::span<const double> a) {
  std::size_t count = 0;
  for (const double x : a) count += std::isnan(x) ? 0 : 1;
  if (count == 0) return std::numeric_limits<double>::quiet_NaN();
  return nansum(a) / static_cast<double>(count);
}

std::vector<double> linspace(double start, double stop, std::size_t num) {
  std::vector<double> y(num);
  if (num == 0) return y;
  const double div = static_cast<double>(num - 1);
  const double delta = stop - start;
  const double step = num > 1 ? delta / div : delta;
  for (std::size_t i = 0; i < num; ++i) y[i] = static_cast<double>(i) * step + start;
  if (num > 1) y[num - 1] = stop;
  return y;
}

double round(double x, int decimals) {
  const double f = std::pow(10.0, decimals);
  return std::nearbyint(x * f) / f;
}

double interp(double x, std::span<const double> xp, std::span<const double> fp, double right) {
  const std::size_t n = xp.size();
  if (std::isnan(x)) return x;
  if (n == 1) {
    if (x < xp[0]) return fp[0];
    if (x > xp[0]) return right;
    return fp[0];
  }
  if (x < xp[0]) return fp[0];
  if (x > xp[n - 1]) return right;
  if (x == xp[n - 1]) return fp[n - 1];
  // j with xp[j] <= x < xp[j+1]
  std::size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (xp[mid] <= x)
      lo = mid;
    else
      hi = mid;
  }
  const std::size_t j = lo;
  if (xp[j] == x) return fp[j];
  const double slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j]);
  double res = slope * (x - xp[j]) + fp[j];
  if (std::isnan(res)) {
    res = slope * (x - xp[j + 1]) + fp[j + 1];
    if (std::isnan(res) && fp[j] == fp[j + 1]) res = fp[j];
  }
  return res;
}

}  // namespace scoretrack::eval::numpy
