#include "scoretrack/core/presets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../io/test_files.hpp"
#include "scoretrack/core/error.hpp"

namespace scoretrack {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Presets, EmbedEveryFileOfConfigsByteForByte) {
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(SCORETRACK_SOURCE_DIR) / "configs")) {
    if (e.path().extension() != ".json") continue;
    ++files;
    const std::string name = e.path().stem().string();
    const auto it = std::find_if(builtin_presets().begin(), builtin_presets().end(),
                                 [&](const Preset& p) { return p.name == name; });
    ASSERT_NE(it, builtin_presets().end()) << name;
    EXPECT_EQ(it->text, slurp(e.path())) << name;
  }
  EXPECT_EQ(builtin_presets().size(), files);
}

TEST(Presets, TheKindComesFromTheName) {
  EXPECT_NE(find_preset("ois-clean", PresetKind::ois), nullptr);
  EXPECT_EQ(find_preset("ois-clean", PresetKind::tracker), nullptr);
  EXPECT_NE(find_preset("tracking_nips_2019", PresetKind::eval), nullptr);
  EXPECT_NE(find_preset("sweep-example", PresetKind::grid), nullptr);
  EXPECT_NE(find_preset("scoretrack", PresetKind::tracker), nullptr);
  EXPECT_EQ(preset_names(PresetKind::ois), "ois, ois-clean");
}

TEST(Presets, EveryPresetWithADescriptionKeyShowsIt) {
  for (const auto& p : builtin_presets()) EXPECT_FALSE(preset_description(p).empty()) << p.name;
}

TEST(ReadConfigText, ARegularFileWinsOverAPresetAndAFolderNeverDoes) {
  testing::TempDir dir;
  const auto cwd = fs::current_path();
  fs::current_path(dir.path());
  fs::create_directory("scoretrack");
  const ConfigText from_preset = read_config_text("scoretrack", PresetKind::tracker);
  EXPECT_TRUE(from_preset.builtin);
  EXPECT_EQ(from_preset.source, "preset scoretrack");
  fs::remove("scoretrack");
  dir.write("scoretrack", "{}");
  const ConfigText from_file = read_config_text("scoretrack", PresetKind::tracker);
  EXPECT_FALSE(from_file.builtin);
  EXPECT_EQ(from_file.text, "{}");
  EXPECT_EQ(from_file.source, "scoretrack");
  fs::current_path(cwd);
}

TEST(ReadConfigText, NeitherAFileNorAPresetListsThePresetsOfThatKind) {
  try {
    read_config_text("/no/such/ois", PresetKind::ois);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "/no/such/ois: no such file and no such preset; the persist presets are ois, ois-clean "
                 "(scoretrack presets lists them)");
  }
}

}  // namespace
}  // namespace scoretrack
