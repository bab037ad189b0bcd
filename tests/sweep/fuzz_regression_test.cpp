// Inputs found by the fuzz targets (fuzz/) or in review of the same code paths.
#include <gtest/gtest.h>

#include <filesystem>

#include "../io/test_files.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/sweep/parameter_grid.hpp"
#include "scoretrack/sweep/results_files.hpp"

namespace {

TEST(FuzzRegression, GridFileNumberBeyondDoubleIsAConfigError) {
  scoretrack::testing::TempDir dir;
  EXPECT_THROW(scoretrack::sweep::load_grid_file(dir.write("g.json", R"({"decay": [0, 1e999]})")),
               scoretrack::ConfigError);
}

TEST(FuzzRegression, ResultsLineNumberBeyondDoubleIsAnInputError) {
  scoretrack::testing::TempDir dir;
  dir.write(scoretrack::sweep::kResultsJsonl, "{\"index\": 1e999}\n");
  EXPECT_THROW(scoretrack::sweep::read_results(dir.path()), scoretrack::InputError);
}

TEST(FuzzRegression, GridFileIntegerBeyondLongLongIsAConfigErrorNotAFloatCastOverflow) {
  // {"de": 14886589259623681716}: the value went through a double into long long (UBSan:
  // float-cast-overflow) while the grid was checked against the base config.
  const auto file = std::filesystem::path(SCORETRACK_SOURCE_DIR) / "fuzz" / "regressions" /
                    "sweep_grid_file" / "integer-beyond-long-long";
  EXPECT_THROW(scoretrack::sweep::make_grid(*scoretrack::tracking::preset("cbmot-score"),
                                            scoretrack::sweep::load_grid_file(file), 10000),
               scoretrack::ConfigError);
  EXPECT_THROW(
      scoretrack::sweep::make_grid(*scoretrack::tracking::preset("cbmot-score"),
                                   {scoretrack::sweep::parse_axis("max_age=14886589259623681716")}, 10000),
      scoretrack::ConfigError);
}

TEST(FuzzRegression, AGridOverTheLimitIsRefusedBeforeItsValuesAreChecked) {
  // max_age=2:40:1, min_hits=1,2, deletion=0:1e-1:2.5e-7 (31 million configurations): every one of the
  // 400 001 deletion values was checked against the base config before the size was (a fuzz timeout).
  // Now the size comes first, so a bad value in such a grid is not even looked at.
  const auto tracker = *scoretrack::tracking::preset("cbmot-score");
  try {
    scoretrack::sweep::make_grid(
        tracker,
        {scoretrack::sweep::parse_axis("max_age=2:40:1"), scoretrack::sweep::parse_axis("min_hits=1,2"),
         scoretrack::sweep::parse_axis("deletion=0:1e-1:2.5e-7"),
         scoretrack::sweep::parse_axis("decay=0.1,-5")},
        10000);
    FAIL() << "the grid was accepted";
  } catch (const scoretrack::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("more than --max-configs 10000"), std::string::npos) << e.what();
  }
  // Within the limit, the bad value is still found.
  EXPECT_THROW(scoretrack::sweep::make_grid(tracker, {scoretrack::sweep::parse_axis("decay=0.1,-5")}, 10000),
               scoretrack::ConfigError);
}

}  // namespace
