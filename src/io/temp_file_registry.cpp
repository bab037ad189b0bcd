#include "scoretrack/io/temp_file_registry.hpp"

#include <unistd.h>

#include <cerrno>

#include <mutex>
#include <unordered_set>

namespace scoretrack::io {
namespace {

// Process-wide because the code that must clean up on a signal (the CLI's signal thread) cannot know
// which library call, on which thread, owns a temporary file at that moment. Intentionally leaked so
// that it outlives every static destructor: a signal may arrive while the process is exiting.
struct Registry {
  std::mutex mutex;
  std::unordered_set<std::string> paths;
};

Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}

}  // namespace

TempFileRegistration::TempFileRegistration(std::filesystem::path path) : path_(std::move(path)) {
  auto& r = registry();
  const std::lock_guard lock(r.mutex);
  r.paths.insert(path_.string());
}

TempFileRegistration::TempFileRegistration(TempFileRegistration&& other) noexcept
    : path_(std::move(other.path_)) {
  other.path_.clear();
}

TempFileRegistration& TempFileRegistration::operator=(TempFileRegistration&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    other.path_.clear();
  }
  return *this;
}

TempFileRegistration::~TempFileRegistration() {
  release();
}

void TempFileRegistration::release() noexcept {
  if (path_.empty()) return;
  auto& r = registry();
  const std::lock_guard lock(r.mutex);
  r.paths.erase(path_.string());
  path_.clear();
}

std::vector<std::filesystem::path> registered_temp_files() {
  auto& r = registry();
  const std::lock_guard lock(r.mutex);
  return {r.paths.begin(), r.paths.end()};
}

std::size_t remove_registered_temp_files() noexcept {
  auto& r = registry();
  const std::lock_guard lock(r.mutex);
  std::size_t removed = 0;
  for (const auto& p : r.paths) {
    if (::unlink(p.c_str()) == 0) {
      ++removed;
    } else if (errno == EISDIR) {  // a staging folder and what a script drew into it
      std::error_code ec;
      removed += std::filesystem::remove_all(p, ec) > 0 ? 1 : 0;
    }
  }
  r.paths.clear();
  return removed;
}

}  // namespace scoretrack::io
