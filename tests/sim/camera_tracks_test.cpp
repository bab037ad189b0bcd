// `simulate --camera-tracks`: the camera tracker's file, and nothing else changes with the flag.
#include <gtest/gtest.h>

#include <filesystem>

#include "scoretrack/sim/simulate.hpp"
#include "sim_test_support.hpp"

namespace scoretrack::sim {
namespace {

using testing::fresh_dir;
using testing::read_bytes;
using testing::read_json;
using testing::small_options;

TEST(CameraTracks, TheFlagChangesNoByteOfTheOtherFiles) {
  const auto a = fresh_dir("cam_off"), b = fresh_dir("cam_on");
  simulate(small_options(a, 21));
  auto with = small_options(b, 21);
  with.camera_tracks = true;
  simulate(with);
  EXPECT_FALSE(std::filesystem::exists(a / "camera_tracks.json"));
  ASSERT_TRUE(std::filesystem::exists(b / "camera_tracks.json"));
  std::size_t compared = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const auto rel = std::filesystem::relative(e.path(), a);
    EXPECT_EQ(read_bytes(e.path()), read_bytes(b / rel)) << rel;
    ++compared;
  }
  EXPECT_GE(compared, 15u);
}

TEST(CameraTracks, IsADeterministicCenterTrackStyleSubmission) {
  const auto a = fresh_dir("cam_a"), b = fresh_dir("cam_b");
  auto o = small_options(a, 22);
  o.camera_tracks = true;
  simulate(o);
  o.out_dir = b;
  simulate(o);
  EXPECT_EQ(read_bytes(a / "camera_tracks.json"), read_bytes(b / "camera_tracks.json"));
  const auto j = read_json(a / "camera_tracks.json");
  EXPECT_EQ(j["meta"]["use_camera"], true);
  EXPECT_EQ(j["results"].size(), read_json(a / "frames_meta.json")["frames"].size());
  std::size_t boxes = 0;
  for (const auto& [token, list] : j["results"].items()) {
    double previous = 2.0;
    for (const auto& box : list) {
      EXPECT_TRUE(box["tracking_id"].is_number_integer());
      EXPECT_EQ(box["tracking_name"], box["detection_name"]);
      EXPECT_LE(box["tracking_score"].get<double>(), previous);  // descending score
      previous = box["tracking_score"].get<double>();
      ++boxes;
    }
  }
  EXPECT_GT(boxes, 0u);
}

}  // namespace
}  // namespace scoretrack::sim
