// Inputs found by the fuzz targets (fuzz/) or in review of the same code paths.
#include <gtest/gtest.h>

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

}  // namespace
