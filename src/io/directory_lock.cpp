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

DirectoryLock::DirectoryLock(const std::filesystem::path& dir, std::string_view flag)
    : dir_(dir), path_(dir / kFileName) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir_, ec)) {
    created_dir_ = std::filesystem::create_directories(dir_, ec);
    if (ec) throw Error(concat(flag, " ", dir_.string(), ": cannot create the folder: ", ec.message()));
  }
  // The lock file is removed by its holder: a process that opened it just before that removal would lock
  // a file that no longer has the name, so the lock counts only if the name still leads to the locked file.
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
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino)
      return;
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

}  // namespace scoretrack::io
