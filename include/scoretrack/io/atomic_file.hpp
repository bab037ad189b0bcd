#pragma once
// An output file that appears under its final name only when complete: bytes go to a temporary file
// in the same directory, commit() renames it into place, and destruction without commit() removes it.
#include <filesystem>
#include <string>
#include <string_view>

namespace scoretrack::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  ~AtomicFile();

  void write(std::string_view bytes);
  void commit();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temp_path() const { return temp_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  int fd_ = -1;
  bool committed_ = false;
};

// Checks before any work that outputs can be written under `dir` (created later if missing), so that a
// long run cannot fail at its end: a ConfigError naming `flag` if the path or an ancestor is a file, or
// the nearest existing directory is not writable.
void check_output_directory(const std::filesystem::path& dir, std::string_view flag);

// The same for one output file (AtomicFile needs its directory to exist): a ConfigError naming `flag` if
// `file` is a directory or its directory does not exist.
void check_output_file(const std::filesystem::path& file, std::string_view flag);

// Writes a whole small file atomically.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace scoretrack::io
