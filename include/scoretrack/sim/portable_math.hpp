#pragma once
// Elementary functions built only from IEEE-exact operations (+, -, *, /, sqrt, frexp, ldexp), so the
// simulator produces bit-identical data on every platform. libm's exp/log/sin/cos are not required to be
// correctly rounded and differ in the last bit between C libraries. Accuracy here is ~1e-15 relative,
// which is all a simulator needs; none of these are meant for general use.
#include <cmath>
#include <numbers>

namespace scoretrack::sim::pmath {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 split in two for exact reduction
inline constexpr double kLn2Lo = 1.90821492927058770002e-10;

inline double exp(double x) {
  if (x > 709.0) return HUGE_VAL;
  if (x < -745.0) return 0.0;
  // x = k ln2 + r with |r| <= ln2 / 2; e^r by its Taylor series (terms beyond r^18/18! are < 1e-19).
  const double kd = std::nearbyint(x / std::numbers::ln2);
  const double r = (x - kd * kLn2Hi) - kd * kLn2Lo;
  double term = 1.0, sum = 1.0;
  for (int n = 1; n <= 18; ++n) {
    term *= r / n;
    sum += term;
  }
  return std::ldexp(sum, static_cast<int>(kd));
}

inline double log(double x) {
  if (!(x > 0.0)) return x == 0.0 ? -HUGE_VAL : std::nan("");
  if (std::isinf(x)) return x;
  int e = 0;
  double m = std::frexp(x, &e);  // x = m 2^e, m in [0.5, 1)
  if (m < std::numbers::sqrt2 / 2) {
    m *= 2.0;
    --e;
  }
  // log m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.172: the odd series converges fast.
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double power = s, sum = 0.0;
  for (int n = 1; n <= 29; n += 2) {
    sum += power / n;
    power *= s2;
  }
  return 2.0 * sum + e * kLn2Lo + e * kLn2Hi;
}

namespace detail {
// sin and cos of |r| <= pi/4 by Taylor series.
inline double sin_small(double r) {
  const double r2 = r * r;
  double term = r, sum = r;
  for (int n = 1; n <= 11; ++n) {
    term *= -r2 / ((2 * n) * (2 * n + 1));
    sum += term;
  }
  return sum;
}
inline double cos_small(double r) {
  const double r2 = r * r;
  double term = 1.0, sum = 1.0;
  for (int n = 1; n <= 11; ++n) {
    term *= -r2 / ((2 * n - 1) * (2 * n));
    sum += term;
  }
  return sum;
}
// x = k pi/2 + r; the simulator's angles are small (|x| < 1e5), so a two-part pi/2 is exact enough.
inline double reduce_half_pi(double x, long& k) {
  constexpr double kHalfPiHi = 1.57079632673412561417e+00;
  constexpr double kHalfPiLo = 6.07710050650619224932e-11;
  const double kd = std::nearbyint(x / (kPi / 2));
  k = static_cast<long>(kd);
  return (x - kd * kHalfPiHi) - kd * kHalfPiLo;
}
}  // namespace detail

inline double sin(double x) {
  long k = 0;
  const double r = detail::reduce_half_pi(x, k);
  switch (((k % 4) + 4) % 4) {
    case 0:
      return detail::sin_small(r);
    case 1:
      return detail::cos_small(r);
    case 2:
      return -detail::sin_small(r);
    default:
      return -detail::cos_small(r);
  }
}

inline double cos(double x) {
  long k = 0;
  const double r = detail::reduce_half_pi(x, k);
  switch (((k % 4) + 4) % 4) {
    case 0:
      return detail::cos_small(r);
    case 1:
      return -detail::sin_small(r);
    case 2:
      return -detail::cos_small(r);
    default:
      return detail::sin_small(r);
  }
}

inline double atan(double x) {
  if (std::isnan(x)) return x;
  if (std::isinf(x)) return x > 0 ? kPi / 2 : -kPi / 2;
  const bool invert = std::fabs(x) > 1.0;
  double t = invert ? 1.0 / x : x;
  // Two argument halvings, atan t = 2 atan(t / (1 + sqrt(1 + t^2))), bring |t| below 0.2.
  t = t / (1.0 + std::sqrt(1.0 + t * t));
  t = t / (1.0 + std::sqrt(1.0 + t * t));
  const double t2 = t * t;
  double power = t, sum = 0.0;
  for (int n = 1; n <= 31; n += 2) {
    sum += ((n / 2) % 2 == 0 ? power : -power) / n;
    power *= t2;
  }
  const double a = 4.0 * sum;
  if (!invert) return a;
  return (x > 0 ? kPi / 2 : -kPi / 2) - a;
}

inline double atan2(double y, double x) {
  if (x > 0) return atan(y / x);
  if (x < 0) return y >= 0 ? atan(y / x) + kPi : atan(y / x) - kPi;
  if (y > 0) return kPi / 2;
  if (y < 0) return -kPi / 2;
  return 0.0;
}

inline double hypot(double x, double y) {
  return std::sqrt(x * x + y * y);
}
inline double sigmoid(double x) {
  return 1.0 / (1.0 + exp(-x));
}
inline double logit(double p) {
  return log(p / (1.0 - p));
}

// Angle wrapped into (-pi, pi].
inline double wrap_angle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

}  // namespace scoretrack::sim::pmath
