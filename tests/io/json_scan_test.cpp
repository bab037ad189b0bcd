#include "scoretrack/io/json_scan.hpp"

#include <gtest/gtest.h>

#include <string>

#include "scoretrack/sim/random.hpp"

namespace scoretrack::io {
namespace {

// Feeds `text` in chunks of `chunk` bytes; returns the end offset found or npos.
std::size_t find_end(const std::string& text, std::size_t chunk) {
  ValueEndFinder f;
  for (std::size_t start = 0; start < text.size(); start += chunk) {
    const std::size_t n = std::min(chunk, text.size() - start);
    const std::size_t r = f.feed(text.data() + start, n);
    if (r != ValueEndFinder::npos) return start + r;
  }
  return ValueEndFinder::npos;
}

// The end offset by a byte-by-byte scan (npos if the value does not end).
std::size_t reference_end(const std::string& v) {
  int d = 0;
  bool in_str = false, esc = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const char c = v[i];
    if (in_str) {
      if (esc)
        esc = false;
      else if (c == '\\')
        esc = true;
      else if (c == '"')
        in_str = false;
      continue;
    }
    if (c == '"')
      in_str = true;
    else if (c == '[' || c == '{')
      ++d;
    else if ((c == ']' || c == '}') && --d == 0)
      return i + 1;
  }
  return ValueEndFinder::npos;
}

TEST(ValueEndFinder, FindsTheMatchingBracketIgnoringBracketsInStrings) {
  const std::string v = R"([{"a": "]]}", "b": [1, 2, {"c": "\"]"}]}, "x\\"] tail)";
  const std::size_t expected = v.find(" tail");
  for (std::size_t chunk : {1u, 2u, 3u, 7u, 15u, 16u, 17u, 31u, 1000u})
    EXPECT_EQ(find_end(v, chunk), expected) << chunk;
}

TEST(ValueEndFinder, ReportsAnUnfinishedValue) {
  EXPECT_EQ(find_end(R"([1, [2, 3], "]")", 4), ValueEndFinder::npos);
}

// Random nested values with strings full of brackets, quotes and escapes: every chunking agrees with
// a simple reference scan.
TEST(ValueEndFinder, AgreesWithAByteByByteReferenceForAnyChunking) {
  sim::Rng rng(7);
  const char alphabet[] = "[]{}\"\\ab1,: ";
  for (int trial = 0; trial < 300; ++trial) {
    std::string v = "[";
    int depth = 1;
    while (depth > 0 && v.size() < 400) {
      const auto r = rng.below(10);
      if (r < 2) {
        v += '[';
        ++depth;
      } else if (r < 4) {
        v += ']';
        --depth;
      } else if (r < 6) {
        v += '"';
        const auto len = rng.below(12);
        for (std::uint64_t k = 0; k < len; ++k) {
          const char c = alphabet[rng.below(sizeof alphabet - 1)];
          if (c == '\\') {
            v += "\\\\";
            v += alphabet[rng.below(4)];
          } else if (c != '"') {
            v += c;
          }
        }
        v += '"';
      } else {
        v += "1.25, ";
      }
    }
    while (depth-- > 0) v += ']';
    v += "    trailing";
    const std::size_t expected = reference_end(v);
    for (std::size_t chunk : {1u, 5u, 16u, 33u, 4096u})
      ASSERT_EQ(find_end(v, chunk), expected) << v << " chunk " << chunk;
  }
}

// Values of a few kilobytes shaped like submissions (long runs of numbers between short strings, some
// with escaped quotes and brackets): the 64-byte blocks, their depth counting and their hand-over to
// the 16-byte steps at escapes agree with the reference for chunkings around the block sizes.
TEST(ValueEndFinder, AgreesWithTheReferenceOnLongValuesAcrossBlockBoundaries) {
  sim::Rng rng(11);
  const std::string pieces[] = {"0.5703841725442215, ",
                                "1955.870044401674, ",
                                "\"car\", ",
                                "\"a[b]\", ",
                                "\"q\\\"]\", ",
                                "\"\\\\\", ",
                                "{\"k\": ",
                                "}, ",
                                "[",
                                "], "};
  for (int trial = 0; trial < 400; ++trial) {
    std::string v = "[";
    int depth = 1;
    const std::uint64_t target = 200 + rng.below(4000);
    while (depth > 0) {
      const auto r = rng.below(sizeof pieces / sizeof pieces[0] + 4);
      const std::string& p = pieces[r < 4 ? 0 : r < 6 ? 1 : r - 4];
      if (p[0] == '[' || p[0] == '{') {
        if (v.size() > target) continue;
        ++depth;
      } else if (p[0] == ']' || p[0] == '}') {
        --depth;
      }
      v += p;
      if (v.size() > target && depth > 0 && rng.below(3) == 0) {
        v += ']';
        --depth;
      }
    }
    v += std::string(rng.below(100), ' ') + "]]";
    const std::size_t expected = reference_end(v);
    for (std::size_t chunk : {1u, 15u, 63u, 64u, 65u, 100u, 129u, 8192u})
      ASSERT_EQ(find_end(v, chunk), expected) << v << " chunk " << chunk;
  }
}

}  // namespace
}  // namespace scoretrack::io
