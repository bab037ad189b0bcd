// Edges of the command line: range errors name the allowed range on one line, huge user strings are not
// echoed whole, numbers beyond float32 are refused with the box's place, --distance-rounding is checked.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <ostream>
#include <string>

#include "../io/test_files.hpp"
#include "cli.hpp"

namespace {

using scoretrack::testing::run;
using scoretrack::testing::TempDir;

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

struct RangeCase {
  const char* args;
  const char* message;
};

// Test names and failure output show the command, not the struct's bytes.
void PrintTo(const RangeCase& c, std::ostream* os) {
  *os << c.args;
}

class CommandLineRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(CommandLineRange, IsRefusedOnOneLineNamingTheAllowedRange) {
  TempDir dir;
  const auto r = run(std::string(GetParam().args) + " --out " + (dir.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  EXPECT_EQ(r.output.find("1.797"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("e+308"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, CommandLineRange,
    ::testing::Values(
        RangeCase{"simulate --scenes 0", "--scenes: expected an integer from 1 to 850, got '0'"},
        RangeCase{"simulate --scenes 2.5", "--scenes: expected an integer from 1 to 850, got '2.5'"},
        RangeCase{"simulate --scenes -1", "--scenes: expected an integer from 1 to 850, got '-1'"},
        RangeCase{"simulate --seed -3", "--seed: expected an integer >= 0, got '-3'"},
        RangeCase{"simulate --samples-per-scene 1", "--samples-per-scene: expected an integer >= 2"},
        RangeCase{"simulate --boxes-per-sample 0", "--boxes-per-sample: expected an integer >= 1"},
        RangeCase{"sweep --jobs x", "--jobs: expected an integer from 0 to 256, got 'x'"},
        RangeCase{"sweep --max-configs 0", "--max-configs: expected an integer >= 1, got '0'"}),
    [](const ::testing::TestParamInfo<RangeCase>& info) {
      std::string name;
      for (const char* p = info.param.args; *p; ++p)
        name += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
      return name + "_" + std::to_string(info.index);
    });

TEST(EvalCommand, ThreadsOutOfRangeAndUnknownDistanceRoundingAreRefused) {
  TempDir dir;
  const std::string base = "eval --results x.json --dataroot " + dir.path().string() + " --output-dir " +
                           (dir.path() / "out").string();
  auto r = run(base + " --threads -2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--threads: expected an integer from 0 to 256, got '-2'"), std::string::npos)
      << r.output;
  r = run(base + " --distance-rounding fast");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--distance-rounding: expected openblas-avx2"), std::string::npos) << r.output;
}

std::string detections_with(const std::string& token, const std::string& translation) {
  return R"({"results": {")" + token + R"(": [{"sample_token": "t", "translation": )" + translation +
         R"(, "size": [2, 4, 1.5], "rotation": [1, 0, 0, 0], "velocity": [0, 0], "detection_name": "car",)"
         R"( "detection_score": 0.5}]}})";
}

TEST(TrackCommand, AHugeSampleTokenIsQuotedByItsPrefixOnly) {
  TempDir dir;
  const std::string token(10'000'000, 'k');
  const auto det = dir.write("det.json", detections_with(token, "[1, 2, 1e300]"));
  const auto frames =
      dir.write("frames.json", R"({"frames": [{"token": "other", "timestamp": 1.0, "first": true}]})");
  const auto out = dir.path() / "tracks.json";
  const auto r = run("track --detections " + det.string() + " --frames " + frames.string() +
                     " --config centerpoint --output " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output.substr(0, 500);
  EXPECT_LT(r.output.size(), 500u) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("(10000000 bytes)"), std::string::npos) << r.output.substr(0, 500);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TrackCommand, ATranslationBeyondFloat32IsRefusedWithTheBoxPlace) {
  TempDir dir;
  const auto det = dir.write("det.json", detections_with("s0", "[1e300, 2, 1]"));
  const auto frames =
      dir.write("frames.json", R"({"frames": [{"token": "s0", "timestamp": 1.0, "first": true}]})");
  const auto out = dir.path() / "tracks.json";
  const auto r = run("track --detections " + det.string() + " --frames " + frames.string() +
                     " --config cbmot-score --output " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(
      r.output.find("det.json: sample s0, box 0: \"translation\" holds 1e+300, beyond the float32 range"),
      std::string::npos)
      << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
