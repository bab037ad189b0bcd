#include <gtest/gtest.h>

#include <string>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"

namespace scoretrack {
namespace {

TEST(Excerpt, ShortStringsAreShownWhole) {
  EXPECT_EQ(excerpt("scene-0103"), "scene-0103");
  EXPECT_EQ(excerpt(std::string(64, 't')), std::string(64, 't'));
}

TEST(Excerpt, LongStringsAreCutAndTheirLengthGiven) {
  EXPECT_EQ(excerpt(std::string(10'000'000, 't')), std::string(64, 't') + "... (10000000 bytes)");
  EXPECT_EQ(excerpt("abcdef", 3), "abc... (6 bytes)");
}

TEST(Excerpt, NeverCutsInsideAUtf8CharacterAndKeepsTheMessageOnOneLine) {
  // "é" is two bytes; a cut after 2 bytes would split the second one.
  EXPECT_EQ(excerpt("a\xC3\xA9\xC3\xA9", 2), "a... (5 bytes)");
  EXPECT_EQ(excerpt("line\nbreak\x7F"), "line\\x0Abreak\\x7F");
}

}  // namespace
}  // namespace scoretrack
