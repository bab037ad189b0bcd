#include "scoretrack/io/splits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "scoretrack/core/error.hpp"
#include "test_files.hpp"

namespace scoretrack::io {
namespace {

// SHA-256 of the sorted names joined by newlines (with a final newline), via coreutils' sha256sum.
std::string digest(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  scoretrack::testing::TempDir dir;
  std::string text;
  for (const auto& n : names) text += n + "\n";
  const auto path = dir.write("names.txt", text);
  std::string cmd = "sha256sum " + path.string();
  FILE* p = popen(cmd.c_str(), "r");
  char buf[65] = {};
  if (p == nullptr || std::fread(buf, 1, 64, p) != 64) return "";
  pclose(p);
  return buf;
}

TEST(Splits, OfficialSceneListsMatchTheDevkitDigests) {
  EXPECT_EQ(digest(*official_split_scenes("val")),
            "d93d05f110816360b4e7cd7f413241e3ef0de90d47adc2987becaf4a230d4359");
  EXPECT_EQ(digest(*official_split_scenes("test")),
            "ceb6c4a825ec001be4ca21870a299e29aed837116c7cbb9cdddcdecb38b09350");
  EXPECT_EQ(digest(*official_split_scenes("mini_train")),
            "5d1e1bf79cb121654747b103c83020d4f7637cdc4f602d74959b0a35cf4c4184");
  EXPECT_EQ(digest(*official_split_scenes("mini_val")),
            "ea8a8f3cdf6efc5e21a51581da322529afbdfe2918a8c8cf3187dde4726621a7");
  EXPECT_EQ(digest(*official_split_scenes("train_detect")),
            "baa79af3ccc828e35cfb6e16e999a518c704290c7291349592974f4543580fc2");
  EXPECT_EQ(digest(*official_split_scenes("train_track")),
            "f36fe6cd15f54ebddbcf48c0174b17379bed31014ffb8b3832e87e4887fac87c");
  EXPECT_EQ(digest(*official_split_scenes("train")),
            "80e7f1b38e4973cc7531ab7df4a37a86b98b5140dcaf1c7600df7db553357314");
}

TEST(Splits, TrainValAndTestCoverOneThousandDistinctScenes) {
  std::set<std::string> all;
  for (const char* s : {"train", "val", "test"}) {
    const auto scenes = official_split_scenes(s);
    all.insert(scenes->begin(), scenes->end());
  }
  EXPECT_EQ(all.size(), 1000u);
  EXPECT_EQ(official_split_scenes("val")->size(), 150u);
}

TEST(Splits, VersionMustFitTheSplitAndCustomSplitsComeFromSplitsJson) {
  EXPECT_THROW(resolve_split("val", "v1.0-mini", "/nonexistent"), ConfigError);
  EXPECT_EQ(resolve_split("mini_val", "v1.0-mini", "/nonexistent").size(), 2u);
  scoretrack::testing::TempDir dir;
  dir.write("splits.json", R"({"mine": ["scene-0001", "scene-0002"]})");
  EXPECT_EQ(resolve_split("mine", "v1.0-trainval", dir.path().string()).size(), 2u);
  EXPECT_THROW(resolve_split("other", "v1.0-trainval", dir.path().string()), InputError);
  EXPECT_THROW(resolve_split("other", "v1.0-trainval", "/nonexistent"), ConfigError);
}

}  // namespace
}  // namespace scoretrack::io
