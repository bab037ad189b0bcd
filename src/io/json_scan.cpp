#include "scoretrack/io/json_scan.hpp"

#include <array>
#include <bit>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace scoretrack::io {
namespace {

// Bytes, not bools: the four-byte skip below ORs entries without branching.
constexpr std::array<unsigned char, 256> make_structural_table() {
  std::array<unsigned char, 256> t{};
  t['['] = t[']'] = t['{'] = t['}'] = t['"'] = 1;
  return t;
}
constexpr auto kStructural = make_structural_table();

}  // namespace

std::size_t ValueEndFinder::feed(const char* data, std::size_t size) {
  std::size_t i = 0;
#if defined(__SSE2__)
  // 16 bytes at a time: a bit mask of the bytes that can change the state, then one step per set bit.
  // Numbers dominate the text, so most bytes are skipped without a branch.
  const __m128i quote = _mm_set1_epi8('"');
  const __m128i backslash = _mm_set1_epi8('\\');
  const __m128i open_a = _mm_set1_epi8('[');
  const __m128i close_a = _mm_set1_epi8(']');
  const __m128i open_o = _mm_set1_epi8('{');
  const __m128i close_o = _mm_set1_epi8('}');
  if (escaped_ && i < size) {
    escaped_ = false;
    ++i;
  }
  while (i + 16 <= size) {
    // 64 bytes at a time where no backslash occurs: the quotes' running parity marks the bytes inside
    // strings, and the brackets outside them change the depth by their counts. Only a block with at
    // least as many closing brackets as the depth can hold the end; it is walked bracket by bracket.
    if (i + 64 <= size) {
      std::uint64_t quotes = 0, backslashes = 0, opens = 0, closes = 0;
      for (int part = 0; part < 4; ++part) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + i + 16 * part));
        const auto bits = [&](__m128i eq) {
          return std::uint64_t{static_cast<unsigned>(_mm_movemask_epi8(eq))} << (16 * part);
        };
        quotes |= bits(_mm_cmpeq_epi8(v, quote));
        backslashes |= bits(_mm_cmpeq_epi8(v, backslash));
        opens |= bits(_mm_or_si128(_mm_cmpeq_epi8(v, open_a), _mm_cmpeq_epi8(v, open_o)));
        closes |= bits(_mm_or_si128(_mm_cmpeq_epi8(v, close_a), _mm_cmpeq_epi8(v, close_o)));
      }
      if (backslashes == 0) {
        std::uint64_t inside = quotes;  // bit k: an odd number of quotes at or before k
        for (int shift = 1; shift < 64; shift *= 2) inside ^= inside << shift;
        if (in_string_) inside = ~inside;
        opens &= ~inside;
        closes &= ~inside;
        if (depth_ > std::popcount(closes)) {
          depth_ += std::popcount(opens) - std::popcount(closes);
        } else {
          for (std::uint64_t brackets = opens | closes; brackets != 0; brackets &= brackets - 1) {
            const int bit = std::countr_zero(brackets);
            if ((opens >> bit) & 1) {
              ++depth_;
            } else if (--depth_ == 0) {
              return i + static_cast<std::size_t>(bit) + 1;
            }
          }
        }
        in_string_ = (inside >> 63) & 1;
        i += 64;
        continue;
      }
    }
    // Otherwise (escapes, or less than 64 bytes left) 16 bytes.
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + i));
    const __m128i special =
        _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(v, quote), _mm_cmpeq_epi8(v, backslash)),
                     _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(v, open_a), _mm_cmpeq_epi8(v, close_a)),
                                  _mm_or_si128(_mm_cmpeq_epi8(v, open_o), _mm_cmpeq_epi8(v, close_o))));
    auto mask = static_cast<unsigned>(_mm_movemask_epi8(special));
    while (mask != 0) {
      const int bit = __builtin_ctz(mask);
      mask &= mask - 1;
      const char c = data[i + static_cast<std::size_t>(bit)];
      if (in_string_) {
        if (c == '\\') {
          if (bit == 15)
            escaped_ = true;
          else
            mask &= ~(1u << (bit + 1));  // the escaped byte cannot end the string
        } else if (c == '"') {
          in_string_ = false;
        }
        continue;
      }
      switch (c) {
        case '"':
          in_string_ = true;
          break;
        case '[':
        case '{':
          ++depth_;
          break;
        case ']':
        case '}':
          if (--depth_ == 0) return i + static_cast<std::size_t>(bit) + 1;
          break;
        default:
          break;  // a backslash outside a string: the parser will reject the slice
      }
    }
    i += 16;
    if (escaped_ && i < size) {
      escaped_ = false;
      ++i;
    }
  }
#endif
  while (i < size) {
    if (in_string_) {
      if (escaped_) {
        escaped_ = false;
        ++i;
        continue;
      }
      // Strings are short (tokens, class names); memchr finds their end at memory speed.
      const char* quote = static_cast<const char*>(std::memchr(data + i, '"', size - i));
      const std::size_t stop = quote == nullptr ? size : static_cast<std::size_t>(quote - data);
      const char* back = static_cast<const char*>(std::memchr(data + i, '\\', stop - i));
      if (back != nullptr) {
        escaped_ = true;
        i = static_cast<std::size_t>(back - data) + 1;
        continue;
      }
      if (quote == nullptr) return npos;
      in_string_ = false;
      i = stop + 1;
      continue;
    }
    // Numbers and separators dominate the text; skip them four bytes at a time.
    while (i + 4 <= size && !(kStructural[static_cast<unsigned char>(data[i])] |
                              kStructural[static_cast<unsigned char>(data[i + 1])] |
                              kStructural[static_cast<unsigned char>(data[i + 2])] |
                              kStructural[static_cast<unsigned char>(data[i + 3])])) {
      i += 4;
    }
    while (i < size && !kStructural[static_cast<unsigned char>(data[i])]) ++i;
    if (i >= size) return npos;
    switch (data[i]) {
      case '"':
        in_string_ = true;
        break;
      case '[':
      case '{':
        ++depth_;
        break;
      default:
        if (--depth_ == 0) return i + 1;
    }
    ++i;
  }
  return npos;
}

}  // namespace scoretrack::io
