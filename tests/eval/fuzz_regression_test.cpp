// Inputs found by the fuzz targets (fuzz/) or in review of the same code paths.
#include <gtest/gtest.h>

#include <fstream>

#include "../io/test_files.hpp"
#include "fake_nuscenes.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/eval/ground_truth.hpp"

namespace {

TEST(FuzzRegression, EvalConfigNumberBeyondDoubleIsAConfigError) {
  scoretrack::testing::TempDir dir;
  EXPECT_THROW(scoretrack::eval::load_eval_config(dir.write("e.json", R"({"dist_th_tp": 1e999})")),
               scoretrack::ConfigError);
}

TEST(FuzzRegression, PointCountsThatWouldOverflowAreAnInputErrorNotUndefinedBehaviour) {
  // num_lidar_pts + num_radar_pts in int64 overflowed (UBSan: signed-integer-overflow).
  scoretrack::eval::testing::TempDir dir;
  const auto version = dir.path() / "v1.0-mini";
  scoretrack::eval::testing::synthetic_database().write(version);
  nlohmann::json anns;
  std::ifstream(version / "sample_annotation.json") >> anns;
  anns[0]["num_lidar_pts"] = 9'000'000'000'000'000'000LL;
  anns[0]["num_radar_pts"] = 9'000'000'000'000'000'000LL;
  std::ofstream(version / "sample_annotation.json") << anns.dump();
  scoretrack::eval::GtLoadRequest request{dir.path(), "v1.0-mini", "", {"scene-9001"}};
  try {
    scoretrack::eval::load_ground_truth(request);
    ADD_FAILURE() << "expected InputError";
  } catch (const scoretrack::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("num_lidar_pts"), std::string::npos) << e.what();
  }
}

}  // namespace
