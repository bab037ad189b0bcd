#include "scoretrack/io/staging_directory.hpp"

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "scoretrack/core/error.hpp"

namespace scoretrack::io {
namespace {

std::filesystem::path nearest_existing(std::filesystem::path p) {
  std::error_code ec;
  if (p.empty()) return ".";
  while (!std::filesystem::exists(p, ec)) {
    if (!p.has_parent_path() || p.parent_path() == p || p.parent_path().empty()) return ".";
    p = p.parent_path();
  }
  return p;
}

}  // namespace

StagingDirectory::StagingDirectory(const std::filesystem::path& destination) : destination_(destination) {
  std::string templ = (nearest_existing(destination) / ".scoretrack-staging-XXXXXX").string();
  if (::mkdtemp(templ.data()) == nullptr) {
    throw Error(
        concat(destination.string(), ": cannot create a staging folder beside it: ", std::strerror(errno)));
  }
  path_ = templ;
  registration_ = TempFileRegistration(path_);
}

StagingDirectory::~StagingDirectory() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
  registration_.release();
}

void StagingDirectory::publish() {
  std::error_code ec;
  std::filesystem::create_directories(destination_, ec);
  if (ec) throw Error(concat(destination_.string(), ": cannot create the folder: ", ec.message()));
  for (const auto& entry : std::filesystem::directory_iterator(path_)) {
    if (!entry.is_regular_file()) continue;
    const auto target = destination_ / entry.path().filename();
    std::filesystem::rename(entry.path(), target, ec);
    if (ec) throw Error(concat(target.string(), ": cannot move the file into place: ", ec.message()));
  }
}

}  // namespace scoretrack::io
