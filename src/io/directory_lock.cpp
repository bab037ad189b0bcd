#include "scoretrack/io/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "scoretrack/core/error.hpp"

namespace scoretrack::io {

namespace {

// Whether the name `path` still leads to the file open as `fd`: the holder of the lock removes the lock
// file, so a process that opened it just before that removal locks a file that no longer has the name.
bool still_named(int fd, const std::filesystem::path& path) {
  struct stat held {
  }, named{};
  return ::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
         held.st_ino == named.st_ino;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::filesystem::path& dir, std::string_view flag)
    : dir_(dir), path_(dir / kFileName) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir_, ec)) {
    created_dir_ = std::filesystem::create_directories(dir_, ec);
    if (ec) throw Error(concat(flag, " ", dir_.string(), ": cannot create the folder: ", ec.message()));
  }
  // The lock counts only if the name still leads to the locked file (see still_named).
  for (;;) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(concat(path_.string(), ": cannot create the lock file: ", std::strerror(errno)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw ConfigError(concat(flag, " ", dir_.string(), ": in use by another run (it holds ",
                                 std::string(kFileName),
                                 "); wait for it to finish or choose another folder"));
      throw Error(concat(path_.string(), ": cannot lock: ", std::strerror(err)));
    }
    if (still_named(fd_, path_)) return;
    ::close(fd_);  // the holder removed it meanwhile: take the new one
    fd_ = -1;
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
  if (created_dir_) ::rmdir(dir_.c_str());  // only if it stayed empty
}

DirectoryReadLock::DirectoryReadLock(const std::filesystem::path& dir, std::string_view flag)
    : path_(dir / DirectoryLock::kFileName) {
  if (!std::filesystem::is_directory(dir)) throw Error(concat(flag, " ", dir.string(), ": not a folder"));
  for (;;) {
    fd_ = ::open(path_.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0 && (errno == EACCES || errno == EROFS)) {
      fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd_ < 0 && errno == ENOENT) return;  // read-only and not locked: read without a lock
    }
    if (fd_ < 0) throw Error(concat(path_.string(), ": cannot open the lock file: ", std::strerror(errno)));
    if (::flock(fd_, LOCK_SH | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw ConfigError(concat(flag, " ", dir.string(), ": in use by another run (it holds ",
                                 std::string(DirectoryLock::kFileName),
                                 ") that may still be writing it; wait for it to finish"));
      throw Error(concat(path_.string(), ": cannot lock: ", std::strerror(err)));
    }
    if (still_named(fd_, path_)) return;
    ::close(fd_);
    fd_ = -1;
  }
}

DirectoryReadLock::~DirectoryReadLock() {
  if (fd_ < 0) return;
  // Exclusive only when no other reader holds it: then nobody else can, and the file goes as a writer's does.
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace scoretrack::io
