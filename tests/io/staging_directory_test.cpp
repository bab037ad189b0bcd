#include "scoretrack/io/staging_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "test_files.hpp"

namespace scoretrack::io {
namespace {

using scoretrack::testing::read_file;
using scoretrack::testing::TempDir;

std::size_t staging_folders(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    n += e.path().filename().string().starts_with(".scoretrack-staging-");
  return n;
}

TEST(StagingDirectory, FilesAppearInTheDestinationOnlyWhenPublished) {
  TempDir dir;
  const auto dest = dir.path() / "plots" / "run1";
  {
    StagingDirectory staging(dest);
    EXPECT_EQ(staging.path().parent_path(), dir.path());  // the nearest existing ancestor
    std::ofstream(staging.path() / "a.png") << "a";
    std::filesystem::create_directories(staging.path() / ".input");  // folders are not published
    std::ofstream(staging.path() / ".input" / "x.json") << "x";
    EXPECT_FALSE(std::filesystem::exists(dest));
    staging.publish();
  }
  EXPECT_EQ(read_file(dest / "a.png"), "a");
  EXPECT_FALSE(std::filesystem::exists(dest / ".input"));
  EXPECT_EQ(staging_folders(dir.path()), 0u);
}

TEST(StagingDirectory, AnUnpublishedStagingFolderLeavesNothing) {
  TempDir dir;
  const auto dest = dir.path() / "plots";
  {
    StagingDirectory staging(dest);
    std::ofstream(staging.path() / "a.png") << "a";
  }
  EXPECT_FALSE(std::filesystem::exists(dest));
  EXPECT_EQ(staging_folders(dir.path()), 0u);
}

TEST(StagingDirectory, PublishingReplacesFilesOfTheSameName) {
  TempDir dir;
  dir.write("plots/a.png", "old");
  dir.write("plots/b.png", "kept");
  {
    StagingDirectory staging(dir.path() / "plots");
    EXPECT_EQ(staging.path().parent_path(), dir.path() / "plots");
    std::ofstream(staging.path() / "a.png") << "new";
    staging.publish();
  }
  EXPECT_EQ(read_file(dir.path() / "plots" / "a.png"), "new");
  EXPECT_EQ(read_file(dir.path() / "plots" / "b.png"), "kept");
  EXPECT_EQ(staging_folders(dir.path() / "plots"), 0u);
}

}  // namespace
}  // namespace scoretrack::io
