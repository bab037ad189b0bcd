// Inputs found by the fuzz targets (fuzz/): each once crashed or escaped as a non-library error; the
// saved input is in fuzz/regressions/<target>/.
#include <gtest/gtest.h>

#include <filesystem>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/frames.hpp"
#include "test_files.hpp"

namespace {

const std::filesystem::path kRegressions =
    std::filesystem::path(SCORETRACK_SOURCE_DIR) / "fuzz" / "regressions";

TEST(FuzzRegression, FramesMetaNumberBeyondDoubleIsAnInputError) {
  // nlohmann's out_of_range (406) escaped the parse_error handler: "other error", exit 1.
  EXPECT_THROW(scoretrack::io::read_frames_meta(kRegressions / "frames_meta" / "number-overflow"),
               scoretrack::InputError);
  scoretrack::testing::TempDir dir;
  try {
    scoretrack::io::read_frames_meta(
        dir.write("f.json", R"({"frames": [{"token": "a", "timestamp": 1e999, "first": true}]})"));
    ADD_FAILURE() << "expected InputError";
  } catch (const scoretrack::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a number is out of range"), std::string::npos) << e.what();
  }
}

}  // namespace
