#include "scoretrack/core/input_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "../io/test_files.hpp"
#include "scoretrack/core/error.hpp"

namespace {

using scoretrack::ConfigError;
using scoretrack::InputError;
using scoretrack::InputFileKind;
using scoretrack::read_input_file;
using scoretrack::testing::TempDir;

TEST(InputFile, ReadsTheWholeFile) {
  TempDir dir;
  const std::string bytes(200000, 'x');
  EXPECT_EQ(read_input_file(dir.write("a.json", bytes)), bytes);
}

TEST(InputFile, AFolderIsNamedAsAFolderInTheErrorOfItsKind) {
  TempDir dir;
  try {
    (void)read_input_file(dir.path());
    FAIL() << "a folder was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path().string() + ": is a folder, not a file");
    EXPECT_EQ(e.file(), dir.path().string());
  }
  EXPECT_THROW((void)read_input_file(dir.path(), InputFileKind::config), ConfigError);
}

TEST(InputFile, AMissingFileIsNamed) {
  TempDir dir;
  try {
    (void)read_input_file(dir.path() / "none.json");
    FAIL() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "none.json").string() + ": no such file");
  }
}

}  // namespace
