#pragma once
// An output file that appears under its final name only when complete. On Linux the bytes go to an
// unnamed file in the target's directory (O_TMPFILE), so a process killed in any way (even SIGKILL)
// leaves nothing behind; commit() fsyncs it and links it into place. Where the filesystem has no
// O_TMPFILE, a named temporary file `.NAME.tmp-XXXXXX` in the same directory is used and renamed;
// while it exists it is listed in the temp file registry for the CLI's signal cleanup. Destruction
// without commit() removes the temporary file. After commit() the directory is fsynced as well, so a
// crash or power loss shows either the old file or the complete new one under the final name.
#include <filesystem>
#include <string>
#include <string_view>

#include "scoretrack/io/temp_file_registry.hpp"

namespace scoretrack::io {

enum class TempFileKind {
  automatic,  // O_TMPFILE where supported, else a named temporary file
  named,      // always the named temporary file (the fallback; also for tests)
};

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target, TempFileKind kind = TempFileKind::automatic);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  ~AtomicFile();

  void write(std::string_view bytes);
  void commit();

  const std::filesystem::path& target() const { return target_; }
  // Whether the temporary file is unnamed (O_TMPFILE).
  bool anonymous() const { return anonymous_; }
  // The named temporary file; empty when anonymous().
  const std::filesystem::path& temp_path() const { return temp_.path(); }

 private:
  void link_into_place();

  std::filesystem::path target_;
  std::filesystem::path dir_;
  TempFileRegistration temp_;
  int fd_ = -1;
  bool anonymous_ = false;
  bool committed_ = false;
};

// Checks before any work that outputs can be written under `dir` (created later if missing), so that a
// long run cannot fail at its end: a ConfigError naming `flag` if the path or an ancestor is a file, or
// the nearest existing directory is not writable.
void check_output_directory(const std::filesystem::path& dir, std::string_view flag);

// The same for one output file (AtomicFile needs its directory to exist): a ConfigError naming `flag` if
// `file` is a directory or its directory does not exist.
void check_output_file(const std::filesystem::path& file, std::string_view flag);

// The same for an output file whose folder is created when writing (as output folders are): a
// ConfigError naming `flag` if `file` is a directory, or its folder could not be created or written
// (check_output_directory).
void check_output_file_in_new_folder(const std::filesystem::path& file, std::string_view flag);

// Writes a whole small file atomically.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace scoretrack::io
