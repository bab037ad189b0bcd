#include "scoretrack/io/directory_lock.hpp"

#include <gtest/gtest.h>

#include <string>

#include "scoretrack/core/error.hpp"
#include "test_files.hpp"

namespace scoretrack::io {
namespace {

using scoretrack::testing::TempDir;

TEST(DirectoryLock, ASecondLockOnTheFolderIsRefusedWhileTheFirstLives) {
  TempDir dir;
  const auto folder = dir.path() / "out";
  {
    const DirectoryLock first(folder, "--out");
    EXPECT_TRUE(std::filesystem::exists(folder / DirectoryLock::kFileName));
    try {
      const DirectoryLock second(folder, "--out");
      ADD_FAILURE() << "the folder was locked twice";
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--out " + folder.string()), std::string::npos) << what;
      EXPECT_NE(what.find("in use by another run"), std::string::npos) << what;
    }
  }
  // Released: the lock file is gone, and so is the folder the lock created (it stayed empty).
  EXPECT_FALSE(std::filesystem::exists(folder));
  const DirectoryLock again(folder, "--out");
  EXPECT_TRUE(std::filesystem::exists(folder / DirectoryLock::kFileName));
}

TEST(DirectoryLock, AFolderThatExistedOrGotFilesStays) {
  TempDir dir;
  { const DirectoryLock lock(dir.path(), "--out"); }
  EXPECT_TRUE(std::filesystem::is_directory(dir.path()));
  const auto folder = dir.path() / "new";
  {
    const DirectoryLock lock(folder, "--out");
    dir.write("new/results.jsonl", "{}\n");
  }
  EXPECT_TRUE(std::filesystem::exists(folder / "results.jsonl"));
  EXPECT_FALSE(std::filesystem::exists(folder / DirectoryLock::kFileName));
}

TEST(DirectoryReadLock, ReadersShareTheFolderButExcludeAWriterBothWays) {
  TempDir dir;
  {
    const DirectoryReadLock first(dir.path(), "sweep merge");
    const DirectoryReadLock second(dir.path(), "sweep merge");  // readers do not exclude each other
    EXPECT_THROW(DirectoryLock(dir.path(), "--out"), ConfigError);
  }
  // The last reader removed the lock file; a writer now gets the folder, and keeps readers out.
  EXPECT_FALSE(std::filesystem::exists(dir.path() / DirectoryLock::kFileName));
  const DirectoryLock writer(dir.path(), "--out");
  try {
    const DirectoryReadLock reader(dir.path(), "sweep merge");
    ADD_FAILURE() << "a folder being written was locked for reading";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sweep merge " + dir.path().string()), std::string::npos) << what;
    EXPECT_NE(what.find("in use by another run"), std::string::npos) << what;
  }
}

TEST(DirectoryReadLock, AMissingFolderIsAnErrorAndIsNotCreated) {
  TempDir dir;
  EXPECT_THROW(DirectoryReadLock(dir.path() / "missing", "sweep merge"), Error);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "missing"));
}

}  // namespace
}  // namespace scoretrack::io
