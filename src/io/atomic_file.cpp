#include "scoretrack/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "scoretrack/core/error.hpp"

namespace scoretrack::io {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  const auto dir = target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir)) {
    throw Error(target_.string() + ": output directory " + dir.string() + " does not exist");
  }
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
  std::string name(1, '.');
  name += target_.filename().string();
  name += ".tmp-XXXXXX";
  const std::string pattern = (dir / name).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  fd_ = ::mkstemp(buf.data());
  if (fd_ < 0) throw Error(target_.string() + ": cannot create temporary file: " + std::strerror(errno));
  temp_ = buf.data();
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)),
      temp_(std::move(other.temp_)),
      fd_(other.fd_),
      committed_(other.committed_) {
  other.fd_ = -1;
  other.committed_ = true;
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicFile::write(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(target_.string() + ": write failed: " + std::strerror(errno));
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AtomicFile::commit() {
  // mkstemp creates 0600; results are ordinary files, so give them the usual permissions.
  ::fchmod(fd_, 0644);
  if (::close(fd_) != 0) {
    fd_ = -1;
    throw Error(target_.string() + ": close failed: " + std::strerror(errno));
  }
  fd_ = -1;
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw Error(target_.string() + ": cannot rename temporary file into place: " + ec.message());
  committed_ = true;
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
}

}  // namespace scoretrack::io
