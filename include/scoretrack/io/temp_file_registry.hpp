#pragma once
// The named temporary files alive in this process. io::AtomicFile registers its temporary file while it
// has a name (the fallback where O_TMPFILE is unsupported, and the instant between linking and renaming
// over an existing output), so that the CLI's last resort on a signal, a forced exit when unwinding does
// not finish in time, can remove them. O_TMPFILE files have no name and need no entry.
#include <cstddef>
#include <filesystem>
#include <vector>

namespace scoretrack::io {

// Registers `path` for as long as the object lives (moves transfer the registration).
class TempFileRegistration {
 public:
  TempFileRegistration() = default;
  explicit TempFileRegistration(std::filesystem::path path);
  TempFileRegistration(TempFileRegistration&& other) noexcept;
  TempFileRegistration& operator=(TempFileRegistration&& other) noexcept;
  TempFileRegistration(const TempFileRegistration&) = delete;
  TempFileRegistration& operator=(const TempFileRegistration&) = delete;
  ~TempFileRegistration();

  const std::filesystem::path& path() const { return path_; }
  // Ends the registration (the file was renamed into place or removed).
  void release() noexcept;

 private:
  std::filesystem::path path_;
};

// The registered paths, in no particular order.
std::vector<std::filesystem::path> registered_temp_files();

// Unlinks every registered file (a registered folder with its contents: io::StagingDirectory) and
// returns how many were removed. Safe from any thread; not from a
// signal handler (it takes a mutex): the CLI calls it from its signal-waiting thread.
std::size_t remove_registered_temp_files() noexcept;

}  // namespace scoretrack::io
