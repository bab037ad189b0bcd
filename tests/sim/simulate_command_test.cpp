// The CLI: flags reach the library and invalid ones fail with a non-zero exit status.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "sim_test_support.hpp"

namespace scoretrack::sim {
namespace {

int run(const std::string& args) {
  return std::system((std::string(SCORETRACK_BINARY) + " -q simulate " + args + " 2>/dev/null").c_str());
}

TEST(SimulateCommand, WritesTablesDetectionsAndFramesMeta) {
  const auto dir = testing::fresh_dir("cli");
  ASSERT_EQ(run("--out " + dir.string() +
                " --scenes 2 --seed 4 --samples-per-scene 5 --boxes-per-sample 30 --difficulty hard"),
            0);
  const auto dets = testing::read_json(dir / "detections.json");
  EXPECT_EQ(dets["results"].size(), 10u);
  for (const auto& [token, boxes] : dets["results"].items()) EXPECT_LE(boxes.size(), 30u);
  EXPECT_EQ(testing::read_json(dir / "frames_meta.json")["frames"].size(), 10u);
  EXPECT_EQ(testing::read_json(dir / "v1.0-trainval" / "scene.json").size(), 2u);
}

TEST(SimulateCommand, RejectsASplitOfAnotherVersionAndTooManyScenes) {
  const auto dir = testing::fresh_dir("cli_bad");
  EXPECT_NE(run("--out " + dir.string() + " --scenes 2 --split test"), 0);
  EXPECT_NE(run("--out " + dir.string() + " --scenes 151 --split val"), 0);
  EXPECT_NE(run("--out " + dir.string() + " --scenes 2 --difficulty medium"), 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "detections.json"));
}

int status_of(const std::string& args) {
  const int rc = run(args);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(SimulateCommand, RefusesOptionsThatWouldHaveNoEffect) {
  const auto dir = testing::fresh_dir("cli_ignored");
  EXPECT_EQ(status_of("--out " + dir.string() + " --trainval --scenes 2 --split bogus"), 2);
  EXPECT_EQ(status_of("--out " + dir.string() + " --trainval --scenes 2 --split val"), 2);
  for (const char* flag : {"--scenes 2", "--version v1.0-mini", "--split val", "--boxes-per-sample 3",
                           "--difficulty hard", "--samples-per-scene 3", "--camera-tracks"}) {
    EXPECT_EQ(status_of("--out " + dir.string() + " --ois " + flag), 2) << flag;
  }
  EXPECT_EQ(status_of("--out " + dir.string() + " --odometry-drift 0.1"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "detections.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "ois_frames.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "v1.0-trainval"));
}

TEST(SimulateCommand, MiniSplitWorksWithTheMiniVersion) {
  const auto dir = testing::fresh_dir("cli_mini");
  ASSERT_EQ(
      run("--out " + dir.string() + " --scenes 2 --split mini_val --version v1.0-mini --samples-per-scene 3"),
      0);
  const auto scenes = testing::read_json(dir / "v1.0-mini" / "scene.json");
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[0]["name"], "scene-0103");
  EXPECT_EQ(scenes[1]["name"], "scene-0916");
}

}  // namespace
}  // namespace scoretrack::sim

namespace scoretrack::sim {
namespace {

TEST(SimulateCommand, OisFlagForwardsToThePersistExperiment) {
  const auto dir = testing::fresh_dir("cli_ois");
  ASSERT_EQ(run("--out " + dir.string() + " --seed 3 --ois"), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "ois_frames.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "ois_ground_truth.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "detections.json"));
}

}  // namespace
}  // namespace scoretrack::sim
