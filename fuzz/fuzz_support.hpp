#pragma once
// Shared pieces of the libFuzzer targets: the readers under test take file paths, so each input is put
// into an anonymous in-memory file (memfd) and handed over as /proc/self/fd/N; no disk I/O per run.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "scoretrack/core/error.hpp"

namespace scoretrack::fuzz {

class MemFile {
 public:
  MemFile() : fd_(::memfd_create("scoretrack-fuzz", 0)) {
    if (fd_ < 0) std::abort();
  }
  MemFile(const MemFile&) = delete;
  MemFile& operator=(const MemFile&) = delete;
  ~MemFile() { ::close(fd_); }

  // Replaces the file's contents; returns a path that opens it.
  std::filesystem::path hold(std::string_view bytes) {
    if (::ftruncate(fd_, 0) != 0) std::abort();
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(done));
      if (n <= 0) std::abort();
      done += static_cast<std::size_t>(n);
    }
    return "/proc/self/fd/" + std::to_string(fd_);
  }

 private:
  int fd_;
};

// Runs `fn`; the library's own errors (bad input, bad config) are the expected outcome of most inputs.
// Anything else escaping (std::out_of_range, a JSON library exception, ...) is a bug the CLI would
// report as "other error" instead of naming the file and place, so it is left to crash the target.
template <typename Fn>
void expect_only_library_errors(Fn&& fn) {
  try {
    fn();
  } catch (const scoretrack::Error&) {
  }
}

}  // namespace scoretrack::fuzz
