// Inputs found by the fuzz targets (fuzz/) or in review of the same code paths.
#include <gtest/gtest.h>

#include "../io/test_files.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/tracking/track_runner.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace {

TEST(FuzzRegression, ConfigNumberBeyondDoubleIsAConfigError) {
  scoretrack::testing::TempDir dir;
  EXPECT_THROW(scoretrack::tracking::load_config_file(dir.write("c.json", R"({"decay": 1e999})").string()),
               scoretrack::ConfigError);
}

TEST(FuzzRegression, DetectionMetaNumberBeyondDoubleIsAnInputError) {
  EXPECT_THROW(
      scoretrack::tracking::output_meta_json(std::string(R"({"use_camera": 1e999})"), {}, "det.json"),
      scoretrack::InputError);
}

}  // namespace

namespace {

TEST(FuzzRegression, IntegerParametersBeyondIntAreErrorsNotWrappedValues) {
  scoretrack::testing::TempDir dir;
  // 2^32 + 3 used to become max_age 3.
  EXPECT_THROW(
      scoretrack::tracking::load_config_file(dir.write("c.json", R"({"max_age": 4294967299})").string()),
      scoretrack::ConfigError);
  EXPECT_THROW(scoretrack::tracking::load_config_file(
                   dir.write("d.json", R"({"min_hits": 18446744073709551615})").string()),
               scoretrack::ConfigError);
}

TEST(FuzzRegression, HugeIntegerTextIsAConfigErrorNotAFloatCastOverflow) {
  auto config = *scoretrack::tracking::preset("cbmot-score");
  EXPECT_THROW(scoretrack::tracking::set_parameter(config, "max_age", "100000000000000000000000000000"),
               scoretrack::ConfigError);
}

}  // namespace
