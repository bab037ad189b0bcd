// write_shortest writes the bytes std::to_chars writes, for doubles of every magnitude and the values
// the output files hold (coordinates, float32 sizes and scores, small velocities), checked one by one.
#include "scoretrack/io/shortest_double.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <string_view>

namespace scoretrack::io {
namespace {

std::string via_to_chars(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, r.ptr};
}

std::string via_shortest(double v) {
  char buf[64];
  return {buf, write_shortest(buf, v)};
}

// The first value where the two differ, as text; "" if none.
template <typename Next>
std::string first_difference(std::size_t count, Next next) {
  for (std::size_t i = 0; i < count; ++i) {
    const double v = next();
    if (!std::isfinite(v)) continue;
    const std::string want = via_to_chars(v), got = via_shortest(v);
    if (want != got) return want + " written as " + got;
  }
  return "";
}

TEST(ShortestDouble, AnyBitPatternIsWrittenAsToCharsWritesIt) {
  std::mt19937_64 rng(1);
  EXPECT_EQ(first_difference(1'000'000, [&] { return std::bit_cast<double>(rng()); }), "");
}

TEST(ShortestDouble, ValuesOfTrackingFilesAreWrittenAsToCharsWritesThem) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> coordinate(-3000, 3000), small(-1e-3, 1e-3);
  std::uniform_real_distribution<float> unit(0, 1);
  EXPECT_EQ(first_difference(300'000, [&] { return coordinate(rng); }), "");
  EXPECT_EQ(first_difference(300'000, [&] { return static_cast<double>(unit(rng)); }), "");
  EXPECT_EQ(first_difference(300'000, [&] { return small(rng); }), "");
  // Decimal numbers of few digits at every scale: where fixed and scientific lengths meet.
  std::uniform_int_distribution<int> digits(1, 999999), exponent(-30, 30);
  EXPECT_EQ(first_difference(300'000, [&] { return digits(rng) * std::pow(10.0, exponent(rng)); }), "");
}

TEST(ShortestDouble, EdgeValuesAreWrittenAsToCharsWritesThem) {
  using limits = std::numeric_limits<double>;
  for (double v : {0.0,
                   -0.0,
                   1.0,
                   -1.0,
                   0.1,
                   0.5,
                   1e-5,
                   1e-4,
                   1.5e-5,
                   0.0001234,
                   1e15,
                   1e16,
                   1e17,
                   1e21,
                   1e22,
                   1e23,
                   123456789012345680.0,
                   9007199254740993.0,
                   4.35,
                   1e100,
                   1e-100,
                   5e-324,
                   limits::min(),
                   limits::max(),
                   limits::denorm_min(),
                   limits::epsilon(),
                   2.2250738585072009e-308}) {
    EXPECT_EQ(via_shortest(v), via_to_chars(v));
    EXPECT_EQ(via_shortest(-v), via_to_chars(-v));
  }
  for (int p = -324; p <= 308; ++p) {
    const double v = std::pow(10.0, p);
    EXPECT_EQ(via_shortest(v), via_to_chars(v)) << p;
    EXPECT_EQ(via_shortest(std::nextafter(v, 0.0)), via_to_chars(std::nextafter(v, 0.0))) << p;
    EXPECT_EQ(via_shortest(std::nextafter(v, 2 * v)), via_to_chars(std::nextafter(v, 2 * v))) << p;
  }
  for (std::int64_t i = -100000; i <= 100000; i += 7)
    EXPECT_EQ(via_shortest(double(i)), via_to_chars(double(i)));
}

}  // namespace
}  // namespace scoretrack::io
