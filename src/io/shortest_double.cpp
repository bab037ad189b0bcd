#include "scoretrack/io/shortest_double.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace scoretrack::io {
namespace {

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

int digit_count(std::uint64_t n) {
  int d = 1;
  while (n >= 10) {
    n /= 10;
    ++d;
  }
  return d;
}

// The `count` digits of n, most significant first.
void write_digits(char* out, std::uint64_t n, int count) {
  char* p = out + count;
  while (n >= 100) {
    const auto pair = static_cast<unsigned>(n % 100) * 2;
    n /= 100;
    *--p = kDigitPairs[pair + 1];
    *--p = kDigitPairs[pair];
  }
  if (n >= 10) {
    *--p = kDigitPairs[n * 2 + 1];
    *--p = kDigitPairs[n * 2];
  } else {
    *--p = static_cast<char>('0' + n);
  }
}

}  // namespace

char* write_shortest(char* out, double v) {
  char* const start = out;
  if (std::signbit(v)) *out++ = '-';
  if (v == 0) {
    *out++ = '0';
    return out;
  }
  // v = significand x 10^exponent with the fewest digits that read back to v, the closest of those.
  const auto dec = fmt::detail::dragonbox::to_decimal(v < 0 ? -v : v);
  const std::uint64_t digits = dec.significand;
  const int n = digit_count(digits);
  const int e = dec.exponent;
  const int sci_exp = e + n - 1;  // d.ddd x 10^sci_exp
  const int abs_sci = sci_exp < 0 ? -sci_exp : sci_exp;
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (abs_sci >= 100 ? 3 : 2);
  const int fixed_len = e >= 0 ? n + e : (n + e > 0 ? n + 1 : 2 - e);
  if (fixed_len <= sci_len) {
    if (e >= 0) {  // digits, then zeros
      // Beyond 2^53 the digits of the exact integer can be as short and are closer: to_chars's choice.
      if (e > 0 && std::abs(v) >= 9007199254740992.0) return std::to_chars(start, start + 32, v).ptr;
      write_digits(out, digits, n);
      std::memset(out + n, '0', static_cast<std::size_t>(e));
      return out + n + e;
    }
    if (n + e > 0) {  // a point inside the digits
      const int whole = n + e;
      write_digits(out + 1, digits, n);
      std::memmove(out, out + 1, static_cast<std::size_t>(whole));
      out[whole] = '.';
      return out + n + 1;
    }
    out[0] = '0';  // 0.000ddd
    out[1] = '.';
    std::memset(out + 2, '0', static_cast<std::size_t>(-(n + e)));
    write_digits(out + 2 - (n + e), digits, n);
    return out + 2 - e;
  }
  write_digits(out + 1, digits, n);
  out[0] = out[1];
  char* p = out + 1;
  if (n > 1) {
    *p = '.';
    p += n;
  }
  *p++ = 'e';
  *p++ = sci_exp < 0 ? '-' : '+';
  if (abs_sci >= 100) {
    *p++ = static_cast<char>('0' + abs_sci / 100);
    *p++ = kDigitPairs[(abs_sci % 100) * 2];
    *p++ = kDigitPairs[(abs_sci % 100) * 2 + 1];
  } else {
    *p++ = kDigitPairs[abs_sci * 2];
    *p++ = kDigitPairs[abs_sci * 2 + 1];
  }
  return p;
}

}  // namespace scoretrack::io
