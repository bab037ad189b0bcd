#include "scoretrack/io/frames.hpp"

#include <gtest/gtest.h>

#include "scoretrack/core/error.hpp"
#include "test_files.hpp"

namespace scoretrack::io {
namespace {

using scoretrack::testing::TempDir;

std::string error_of(const std::string& content) {
  TempDir dir;
  try {
    read_frames_meta(dir.write("frames_meta.json", content));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FramesMeta, AFolderIsNamedAsAFolderNotAnEmptyFile) {
  TempDir dir;
  try {
    read_frames_meta(dir.path());
    FAIL() << "a folder was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path().string() + ": is a folder, not a file");
  }
}

TEST(FramesMeta, ReadsCenterPointFrameList) {
  TempDir dir;
  const auto frames = read_frames_meta(
      dir.write("f.json", R"({"frames": [{"token": "a", "timestamp": 1533151603.54759, "first": true},
                               {"token": "b", "timestamp": 1533151604.04759, "first": false},
                               {"token": "c", "timestamp": 10.0, "first": true}]})"));
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[1].token, "b");
  EXPECT_DOUBLE_EQ(frames[0].timestamp, 1533151603.54759);
  EXPECT_TRUE(frames[2].first);
}

TEST(FramesMeta, RejectsBadFrameLists) {
  EXPECT_NE(error_of("").find("empty file"), std::string::npos);
  EXPECT_NE(error_of("{").find("malformed JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"frames": []})").find("no frames"), std::string::npos);
  EXPECT_NE(
      error_of(R"({"frames": [{"token": "a", "timestamp": 1, "first": false}]})").find("must start a scene"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"frames": [{"token": "a", "timestamp": 2, "first": true}, {"token": "b", "timestamp": 2, "first": false}]})")
          .find("frame 1 (token b): timestamp does not increase"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"frames": [{"token": "a", "timestamp": 1, "first": true}, {"token": "a", "timestamp": 2, "first": false}]})")
          .find("duplicate sample token"),
      std::string::npos);
  EXPECT_NE(
      error_of(R"({"frames": [{"token": "a", "timestamp": "1", "first": true}]})").find("\"timestamp\""),
      std::string::npos);
}

// A two-scene database whose sample table lists samples out of order.
void write_tables(const TempDir& dir, const std::string& scene_b_last = "b2") {
  dir.write("v1.0-mini/scene.json", R"([
    {"token": "SA", "name": "scene-0103", "first_sample_token": "a1", "last_sample_token": "a3", "nbr_samples": 3, "log_token": "", "description": ""},
    {"token": "SB", "name": "scene-0916", "first_sample_token": "b1", "last_sample_token": ")" +
                                        scene_b_last +
                                        R"(", "nbr_samples": 2, "log_token": "", "description": ""}])");
  dir.write("v1.0-mini/sample.json", R"([
    {"token": "a3", "timestamp": 3000000, "scene_token": "SA", "prev": "a2", "next": ""},
    {"token": "b1", "timestamp": 9000000, "scene_token": "SB", "prev": "", "next": "b2"},
    {"token": "a1", "timestamp": 1000000, "scene_token": "SA", "prev": "", "next": "a2"},
    {"token": "b2", "timestamp": 9500000, "scene_token": "SB", "prev": "b1", "next": ""},
    {"token": "a2", "timestamp": 1500001, "scene_token": "SA", "prev": "a1", "next": "a3"}])");
}

TEST(FramesFromTables, FollowsTheSampleChainOfEachScene) {
  TempDir dir;
  write_tables(dir);
  const auto frames = frames_from_tables(dir.path(), "v1.0-mini", {"scene-0916", "scene-0103"});
  ASSERT_EQ(frames.size(), 5u);
  const char* order[] = {"b1", "b2", "a1", "a2", "a3"};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(frames[i].token, order[i]);
  EXPECT_TRUE(frames[0].first);
  EXPECT_FALSE(frames[1].first);
  EXPECT_TRUE(frames[2].first);
  EXPECT_DOUBLE_EQ(frames[3].timestamp, 1500001 * 1e-6);  // as CenterPoint's frames_meta.json
}

TEST(FramesFromTables, RejectsBrokenChainsAndMissingTables) {
  TempDir dir;
  write_tables(dir, "b9");
  EXPECT_THROW(frames_from_tables(dir.path(), "v1.0-mini", {"scene-0916"}), InputError);
  EXPECT_THROW(frames_from_tables(dir.path(), "v1.0-mini", {"scene-9999"}), InputError);
  // A split only selects the scenes present, but must select at least one.
  EXPECT_EQ(
      frames_from_tables(dir.path(), "v1.0-mini", {"scene-9999", "scene-0103"}, SceneSelection::present_only)
          .size(),
      3u);
  EXPECT_THROW(frames_from_tables(dir.path(), "v1.0-mini", {"scene-9999"}, SceneSelection::present_only),
               InputError);
  EXPECT_THROW(frames_from_tables(dir.path(), "v1.0-trainval", {"scene-0916"}), InputError);
}

}  // namespace
}  // namespace scoretrack::io
