#include "scoretrack/core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "scoretrack/core/error.hpp"

namespace scoretrack {

std::string not_a_file_reason(int fd) {
  struct stat st {};
  // Reading a folder fails with EISDIR only at the first read, in words that do not say what is wrong.
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) return "is a folder, not a file";
  return "";
}

std::string read_input_file(const std::filesystem::path& path, InputFileKind kind) {
  const auto fail = [&](const std::string& why) {
    if (kind == InputFileKind::config) throw ConfigError(path.string() + ": " + why);
    throw InputError(path.string(), "", why);
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(errno == ENOENT ? "no such file" : std::string("cannot open: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (const auto why = not_a_file_reason(fd); !why.empty()) fail(why);
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(std::string("read failed: ") + std::strerror(errno));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace scoretrack
