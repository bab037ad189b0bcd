// AtomicFile: unnamed (O_TMPFILE) and named temporary files, commit, replacement, cleanup, and the temp
// file registry the CLI's signal handling relies on.
#include "scoretrack/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/temp_file_registry.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using scoretrack::io::AtomicFile;
using scoretrack::io::TempFileKind;
using scoretrack::testing::read_file;
using scoretrack::testing::TempDir;

namespace {

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

bool registered(const fs::path& p) {
  const auto all = scoretrack::io::registered_temp_files();
  return std::find(all.begin(), all.end(), p) != all.end();
}

TEST(AtomicFile, UnnamedWhileWrittenAndComplete0644FileAfterCommit) {
  TempDir dir;
  const auto target = dir.path() / "out.json";
  AtomicFile f(target);
  ASSERT_TRUE(f.anonymous()) << "O_TMPFILE is expected on the test's filesystem (ext4, tmpfs)";
  EXPECT_TRUE(f.temp_path().empty());
  f.write("hello ");
  f.write("world");
  EXPECT_EQ(entries(dir.path()), 0u) << "nothing may have a name before commit";
  f.commit();
  EXPECT_EQ(read_file(target), "hello world");
  EXPECT_EQ(entries(dir.path()), 1u);
  struct stat st {};
  ASSERT_EQ(::stat(target.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(AtomicFile, CommitReplacesAnExistingFileAndLeavesNoTemporaryName) {
  for (const auto kind : {TempFileKind::automatic, TempFileKind::named}) {
    TempDir dir;
    const auto target = dir.write("out.json", "old contents, longer than the new ones");
    AtomicFile f(target, kind);
    f.write("new");
    EXPECT_EQ(read_file(target), "old contents, longer than the new ones");
    f.commit();
    EXPECT_EQ(read_file(target), "new");
    EXPECT_EQ(entries(dir.path()), 1u);
    EXPECT_TRUE(scoretrack::io::registered_temp_files().empty());
  }
}

TEST(AtomicFile, DestructionWithoutCommitLeavesNothingInEitherKind) {
  for (const auto kind : {TempFileKind::automatic, TempFileKind::named}) {
    TempDir dir;
    {
      AtomicFile f(dir.path() / "out.json", kind);
      f.write("partial");
    }
    EXPECT_EQ(entries(dir.path()), 0u);
    EXPECT_TRUE(scoretrack::io::registered_temp_files().empty());
  }
}

TEST(AtomicFile, NamedTemporaryFileIsRegisteredUntilCommit) {
  TempDir dir;
  AtomicFile f(dir.path() / "out.json", TempFileKind::named);
  EXPECT_FALSE(f.anonymous());
  const auto temp = f.temp_path();
  EXPECT_TRUE(fs::exists(temp));
  EXPECT_EQ(temp.parent_path(), dir.path());
  EXPECT_EQ(temp.filename().string().rfind(".out.json.tmp-", 0), 0u) << temp;
  EXPECT_TRUE(registered(temp));
  f.commit();
  EXPECT_FALSE(registered(temp));
  EXPECT_FALSE(fs::exists(temp));
}

TEST(AtomicFile, RegistryCleanupRemovesLiveNamedTemporaryFiles) {
  TempDir dir;
  AtomicFile a(dir.path() / "a.json", TempFileKind::named);
  AtomicFile b(dir.path() / "b.json", TempFileKind::named);
  AtomicFile c(dir.path() / "c.json");  // unnamed: nothing to remove
  a.write("x");
  EXPECT_EQ(entries(dir.path()), 2u);
  EXPECT_EQ(scoretrack::io::remove_registered_temp_files(), 2u);
  EXPECT_EQ(entries(dir.path()), 0u);
  EXPECT_TRUE(scoretrack::io::registered_temp_files().empty());
}

TEST(AtomicFile, MovedFileKeepsItsRegistration) {
  TempDir dir;
  AtomicFile a(dir.path() / "a.json", TempFileKind::named);
  const auto temp = a.temp_path();
  AtomicFile b(std::move(a));
  EXPECT_TRUE(registered(temp));
  b.write("moved");
  b.commit();
  EXPECT_EQ(read_file(dir.path() / "a.json"), "moved");
  EXPECT_FALSE(registered(temp));
}

TEST(AtomicFile, EnvironmentCanForceTheNamedFallback) {
  TempDir dir;
  ::setenv("SCORETRACK_TMPFILE", "named", 1);
  AtomicFile f(dir.path() / "out.json");
  ::unsetenv("SCORETRACK_TMPFILE");
  EXPECT_FALSE(f.anonymous());
  EXPECT_TRUE(fs::exists(f.temp_path()));
}

TEST(AtomicFile, MissingDirectoryIsAnError) {
  TempDir dir;
  EXPECT_THROW(AtomicFile(dir.path() / "nope" / "out.json"), scoretrack::Error);
}

}  // namespace
