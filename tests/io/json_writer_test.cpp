#include "scoretrack/io/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace scoretrack::io {
namespace {

TEST(JsonWriter, NumbersRoundTripAndStringsAreEscaped) {
  std::string out;
  JsonWriter w([&](std::string_view s) { out.append(s); }, 16);
  w.raw('[')
      .number(0.1)
      .raw(',')
      .number(1533151603.54759)
      .raw(',')
      .integer(-42)
      .raw(',')
      .string("a\"b\\c\n\x01");
  w.raw(',').string("0123456789abcdef0123456789abcdef").raw(',').boolean(true).raw(']');
  w.flush();
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j[0].get<double>(), 0.1);
  EXPECT_EQ(j[1].get<double>(), 1533151603.54759);
  EXPECT_EQ(j[2], -42);
  EXPECT_EQ(j[3], "a\"b\\c\n\x01");
  EXPECT_EQ(j[4], "0123456789abcdef0123456789abcdef");
  EXPECT_EQ(j[5], true);
}

TEST(JsonWriter, NonFiniteNumbersAreWrittenAsPythonDoes) {
  std::string out;
  JsonWriter w([&](std::string_view s) { out.append(s); });
  w.number(std::nan(""))
      .raw(' ')
      .number(std::numeric_limits<double>::infinity())
      .raw(' ')
      .number(-std::numeric_limits<double>::infinity());
  w.flush();
  EXPECT_EQ(out, "NaN Infinity -Infinity");
}

}  // namespace
}  // namespace scoretrack::io
