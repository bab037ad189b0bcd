#pragma once
// An exclusive lock on an output folder for as long as the object lives, so that two processes cannot
// interleave their files in it (two sweeps on one --out), and a shared one for readers of those files. The
// lock is flock(2) on DIR/.scoretrack.lock: the kernel releases it when the holder exits in any way (SIGKILL
// included), so a crashed run never leaves the folder locked. On NFS, Linux emulates flock with fcntl
// byte-range locks (shared across clients); on filesystems without working locks the folder is not protected.
#include <filesystem>
#include <string_view>

namespace scoretrack::io {

class DirectoryLock {
 public:
  // Creates `dir` (and its parents) if missing and takes the lock without waiting. Throws ConfigError
  // naming `flag` and the folder when another process holds it, Error when the lock cannot be taken.
  DirectoryLock(const std::filesystem::path& dir, std::string_view flag);
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  // Removes the lock file (before releasing the lock, see the constructor) and the folder if this lock
  // created it and it stayed empty.
  ~DirectoryLock();

  static constexpr std::string_view kFileName = ".scoretrack.lock";

 private:
  std::filesystem::path dir_;
  std::filesystem::path path_;
  int fd_ = -1;
  bool created_dir_ = false;
};

// A shared lock on a folder that a DirectoryLock's holder writes, for readers of its files (`sweep merge`
// reading the shards): while it lives no DirectoryLock on the folder can be taken, and it cannot be taken
// while one is held. Readers do not exclude each other. A folder this process cannot write to and that
// has no lock file is read without a lock.
class DirectoryReadLock {
 public:
  // Takes the lock without waiting; throws ConfigError naming `flag` and the folder when a DirectoryLock
  // holds it, Error when the lock cannot be taken. The folder must exist.
  DirectoryReadLock(const std::filesystem::path& dir, std::string_view flag);
  DirectoryReadLock(const DirectoryReadLock&) = delete;
  DirectoryReadLock& operator=(const DirectoryReadLock&) = delete;
  // The last reader to leave removes the lock file.
  ~DirectoryReadLock();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace scoretrack::io
