#include "scoretrack/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "scoretrack/core/error.hpp"

namespace scoretrack::io {
namespace {

// A hidden name next to the target: ".NAME" + suffix. Appended piecewise: GCC 12 warns falsely
// (-Wrestrict) on "." + std::string.
std::filesystem::path hidden_name(const std::filesystem::path& dir, const std::filesystem::path& target,
                                  std::string_view suffix) {
  std::string name(1, '.');
  name += target.filename().string();
  name += suffix;
  return dir / name;
}

// Makes a completed rename or link durable: without it a power loss may forget the new name even
// though the data were synced. Best effort: some filesystems refuse fsync on directories.
void sync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target, TempFileKind kind) : target_(std::move(target)) {
  dir_ = target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir_)) {
    throw Error(target_.string() + ": output directory " + dir_.string() + " does not exist");
  }
  // SCORETRACK_TMPFILE=named forces the fallback: for its tests, and for filesystems that accept
  // O_TMPFILE but cannot link the file.
  if (const char* env = std::getenv("SCORETRACK_TMPFILE"); env && std::string_view(env) == "named")
    kind = TempFileKind::named;
#ifdef O_TMPFILE
  // Linking an unnamed file into place needs /proc/self/fd (or privileges); without it, or on
  // filesystems without O_TMPFILE (EOPNOTSUPP, EISDIR on old kernels), use a named temporary file.
  if (kind == TempFileKind::automatic && ::access("/proc/self/fd", X_OK) == 0) {
    fd_ = ::open(dir_.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
    if (fd_ >= 0) {
      anonymous_ = true;
      return;
    }
  }
#else
  (void)kind;
#endif
  const std::string pattern = hidden_name(dir_, target_, ".tmp-XXXXXX").string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  fd_ = ::mkostemp(buf.data(), O_CLOEXEC);
  if (fd_ < 0) throw Error(target_.string() + ": cannot create temporary file: " + errno_text());
  temp_ = TempFileRegistration(buf.data());
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)),
      dir_(std::move(other.dir_)),
      temp_(std::move(other.temp_)),
      fd_(other.fd_),
      anonymous_(other.anonymous_),
      committed_(other.committed_) {
  other.fd_ = -1;
  other.committed_ = true;
}

AtomicFile::~AtomicFile() {
  // An unnamed file disappears with its descriptor; a named one is removed.
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.path().empty()) ::unlink(temp_.path().c_str());
}

void AtomicFile::write(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(target_.string() + ": write failed: " + errno_text());
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AtomicFile::link_into_place() {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd_);
  // 0 or the errno of the failure.
  const auto link_as = [&](const std::filesystem::path& name) {
    if (::linkat(fd_, "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH) == 0) return 0;
    if (errno == EEXIST) return EEXIST;
    // AT_EMPTY_PATH needs CAP_DAC_READ_SEARCH; the /proc link works for everyone.
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) return 0;
    return errno;
  };
  int err = link_as(target_);
  if (err == 0) return;
  if (err != EEXIST) {
    throw Error(target_.string() + ": cannot link the output into place: " + std::strerror(err));
  }
  // linkat never replaces a file: an existing output is replaced by linking under a temporary name and
  // renaming that over it (rename is atomic). The name is registered before it exists, so that the
  // signal cleanup cannot miss it.
  for (unsigned attempt = 0;; ++attempt) {
    const auto name =
        hidden_name(dir_, target_, ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(attempt));
    TempFileRegistration registration(name);
    err = link_as(name);
    if (err == EEXIST) continue;
    if (err != 0) {
      throw Error(target_.string() + ": cannot link the output into place: " + std::strerror(err));
    }
    if (::rename(name.c_str(), target_.c_str()) != 0) {
      const std::string why = errno_text();
      ::unlink(name.c_str());
      throw Error(target_.string() + ": cannot rename the output into place: " + why);
    }
    return;
  }
}

void AtomicFile::commit() {
  // Temporary files are created 0600 (mkstemp) or under the umask: results are ordinary files.
  ::fchmod(fd_, 0644);
  // The data reach the disk before the name does: a crash never shows a truncated file under it.
  if (::fsync(fd_) != 0) throw Error(target_.string() + ": fsync failed: " + errno_text());
  if (anonymous_) link_into_place();
  if (::close(fd_) != 0) {
    fd_ = -1;
    throw Error(target_.string() + ": close failed: " + errno_text());
  }
  fd_ = -1;
  if (!anonymous_) {
    std::error_code ec;
    std::filesystem::rename(temp_.path(), target_, ec);
    if (ec) throw Error(target_.string() + ": cannot rename temporary file into place: " + ec.message());
    temp_.release();
  }
  committed_ = true;
  sync_directory(dir_);
}

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  AtomicFile file(target);
  file.write(bytes);
  file.commit();
}

}  // namespace scoretrack::io

namespace scoretrack::io {

void check_output_directory(const std::filesystem::path& dir, std::string_view flag) {
  const auto fail = [&](const std::string& why) {
    throw ConfigError(std::string(flag) + " " + dir.string() + ": " + why);
  };
  std::error_code ec;
  // The directory itself, or the nearest ancestor that exists (the rest is created when writing).
  std::filesystem::path p = dir.empty() ? std::filesystem::path(".") : dir;
  while (!std::filesystem::exists(p, ec)) {
    if (!p.has_parent_path() || p.parent_path() == p) {
      p = ".";
      break;
    }
    p = p.parent_path();
  }
  if (!std::filesystem::is_directory(p, ec)) {
    fail(p == dir ? "exists and is not a directory" : p.string() + " is not a directory");
  }
  if (::access(p.c_str(), W_OK) != 0) fail(p.string() + " is not writable: " + std::strerror(errno));
}

void check_output_file(const std::filesystem::path& file, std::string_view flag) {
  const auto fail = [&](const std::string& why) {
    throw ConfigError(std::string(flag) + " " + file.string() + ": " + why);
  };
  if (std::filesystem::is_directory(file)) fail("is a directory");
  const auto parent = file.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    fail(parent.string() + (std::filesystem::exists(parent) ? " is not a directory" : " does not exist"));
  const std::filesystem::path dir = parent.empty() ? std::filesystem::path(".") : parent;
  if (::access(dir.c_str(), W_OK) != 0) fail(dir.string() + " is not writable: " + std::strerror(errno));
}

void check_output_file_in_new_folder(const std::filesystem::path& file, std::string_view flag) {
  if (std::filesystem::is_directory(file))
    throw ConfigError(std::string(flag) + " " + file.string() + ": is a directory");
  const auto parent = file.parent_path();
  check_output_directory(parent.empty() ? std::filesystem::path(".") : parent, flag);
}

}  // namespace scoretrack::io
