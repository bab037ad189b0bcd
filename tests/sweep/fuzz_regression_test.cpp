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

}  // namespace
