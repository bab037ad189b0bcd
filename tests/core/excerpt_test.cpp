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

TEST(Excerpt, SamplePlacesAndQuotedValuesAreExcerpts) {
  EXPECT_EQ(sample_place("s1"), "sample s1");
  EXPECT_EQ(sample_place(std::string(1'000'000, 't')),
            "sample " + std::string(64, 't') + "... (1000000 bytes)");
  EXPECT_EQ(in_quotes("car"), "'car'");
  EXPECT_EQ(in_quotes(std::string(100, 'x') + "\n"), "'" + std::string(64, 'x') + "... (101 bytes)'");
}

}  // namespace
}  // namespace scoretrack
