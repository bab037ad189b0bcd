#include <gtest/gtest.h>

#include "scoretrack/sim/simulate.hpp"
#include "sim_test_support.hpp"

namespace scoretrack::sim {
namespace {

using testing::fresh_dir;
using testing::read_bytes;
using testing::small_options;

const char* const kFiles[] = {"detections.json",
                              "frames_meta.json",
                              "v1.0-trainval/sample_annotation.json",
                              "v1.0-trainval/sample.json",
                              "v1.0-trainval/ego_pose.json",
                              "v1.0-trainval/instance.json",
                              "v1.0-trainval/scene.json",
                              "v1.0-trainval/log.json"};

TEST(SimulateDeterminism, SameSeedGivesByteIdenticalFiles) {
  const auto a = fresh_dir("det_a"), b = fresh_dir("det_b");
  simulate(small_options(a, 11));
  simulate(small_options(b, 11));
  for (const char* f : kFiles) EXPECT_EQ(read_bytes(a / f), read_bytes(b / f)) << f;
}

TEST(SimulateDeterminism, DifferentSeedGivesDifferentData) {
  const auto a = fresh_dir("det_c"), b = fresh_dir("det_d");
  simulate(small_options(a, 11));
  simulate(small_options(b, 12));
  EXPECT_NE(read_bytes(a / "detections.json"), read_bytes(b / "detections.json"));
  EXPECT_NE(read_bytes(a / "v1.0-trainval/sample_annotation.json"),
            read_bytes(b / "v1.0-trainval/sample_annotation.json"));
}

TEST(SimulateDeterminism, ScenesDoNotDependOnHowManyAreGenerated) {
  // Each scene has its own forked stream: the first scenes of a longer run equal a shorter run's.
  const auto a = fresh_dir("det_e"), b = fresh_dir("det_f");
  auto short_run = small_options(a, 5);
  short_run.scenes = 1;
  auto long_run = small_options(b, 5);
  long_run.scenes = 3;
  simulate(short_run);
  simulate(long_run);
  const auto first = read_bytes(a / "frames_meta.json");
  const auto longer = read_bytes(b / "frames_meta.json");
  ASSERT_GT(first.size(), 3u);
  EXPECT_EQ(longer.substr(0, first.size() - 2), first.substr(0, first.size() - 2));
}

}  // namespace
}  // namespace scoretrack::sim
