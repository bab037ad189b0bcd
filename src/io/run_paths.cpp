#include "scoretrack/io/run_paths.hpp"

#include <fnmatch.h>
#include <sys/stat.h>

#include <system_error>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"

namespace scoretrack::io {
namespace {

namespace fs = std::filesystem;

// The absolute path with its existing part resolved (symlinks, "..") and no trailing separator.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p.empty() ? fs::path(".") : p, ec);
  if (ec) abs = p;
  fs::path out = fs::weakly_canonical(abs, ec);
  if (ec) out = abs.lexically_normal();
  while (!out.has_filename() && out.has_relative_path()) out = out.parent_path();
  return out;
}

bool is_pattern(const std::string& name) {
  return name.find_first_of("*?[") != std::string::npos;
}

// Whether `file` is one of the `names` a run writes into `folder`.
bool written_into(const fs::path& file, const fs::path& folder, const std::vector<std::string>& names,
                  std::string* which) {
  const fs::path f = resolved(file);
  for (const auto& name : names) {
    const bool hit = is_pattern(name) ? same_file(f.parent_path(), folder) &&
                                            ::fnmatch(name.c_str(), f.filename().c_str(), 0) == 0
                                      : same_file(folder / name, file);
    if (hit) {
      *which = name;
      return true;
    }
  }
  return false;
}

// A name both folders' runs write, when they are the same folder.
bool overlap(const RunPath& a, const RunPath& b, std::string* which) {
  if (!same_file(a.path, b.path)) return false;
  for (const auto& x : a.names)
    for (const auto& y : b.names)
      if (::fnmatch(x.c_str(), y.c_str(), 0) == 0 || ::fnmatch(y.c_str(), x.c_str(), 0) == 0) {
        *which = is_pattern(x) ? y : x;
        return true;
      }
  return false;
}

bool is_output_file(PathRole r) {
  return r == PathRole::output || r == PathRole::output_new_folder;
}

// " (PATH, the same file)" when `b` is spelled otherwise than `a`.
std::string spelled(const RunPath& a, const RunPath& b) {
  return a.path == b.path ? "" : " " + b.path.string() + " (the same file)";
}

}  // namespace

bool same_file(const fs::path& a, const fs::path& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  return resolved(a) == resolved(b);
}

void check_run_paths(std::string_view command, const std::vector<RunPath>& paths) {
  std::vector<RunPath> given;
  for (const auto& p : paths) {
    if (p.path.empty()) continue;
    std::error_code ec;
    switch (p.role) {
      case PathRole::input:
        if (fs::is_directory(p.path, ec))
          throw ConfigError(p.flag + " " + p.path.string() + ": is a folder, not a file");
        break;
      case PathRole::config:
        // A preset name is no file of the run; a folder of that name is left to the config reader.
        if (!fs::is_regular_file(p.path, ec)) continue;
        break;
      case PathRole::output:
        check_output_file(p.path, p.flag);
        break;
      case PathRole::output_new_folder:
        check_output_file_in_new_folder(p.path, p.flag);
        break;
      case PathRole::output_folder:
        check_output_directory(p.path, p.flag);
        break;
    }
    given.push_back(p);
  }
  const std::string cmd(command);
  const auto refuse = [&](const std::string& what) { throw ConfigError(cmd + ": " + what); };
  for (std::size_t i = 0; i < given.size(); ++i) {
    const RunPath& a = given[i];
    for (std::size_t j = 0; j < given.size(); ++j) {
      if (i == j) continue;
      const RunPath& b = given[j];
      const bool b_input = b.role == PathRole::input || b.role == PathRole::config;
      std::string name;
      if (is_output_file(a.role)) {
        // Each pair once: the later flag is named as the duplicate of the earlier one.
        if (is_output_file(b.role) && j < i && same_file(a.path, b.path))
          refuse(a.flag + " " + a.path.string() + " is also " + b.flag + spelled(a, b) +
                 "; choose another path");
        if (b_input && same_file(a.path, b.path))
          refuse(a.flag + " " + a.path.string() + " is the " + b.flag + " input" + spelled(a, b) +
                 "; choose another path");
        if (b.role == PathRole::output_folder && same_file(a.path, b.path))
          refuse(a.flag + " " + a.path.string() + " is also " + b.flag + " (a folder); choose another path");
        if (b.role == PathRole::output_folder && written_into(a.path, b.path, b.names, &name))
          refuse(a.flag + " " + a.path.string() + " is a file " + b.flag + " " + b.path.string() +
                 " writes (" + name + "); choose another path");
      }
      if (a.role == PathRole::output_folder) {
        if (b_input && written_into(b.path, a.path, a.names, &name))
          refuse(a.flag + " " + a.path.string() + " writes " + name + " over the " + b.flag + " input " +
                 b.path.string() + "; choose another folder");
        if (b.role == PathRole::output_folder && j < i && overlap(a, b, &name))
          refuse(a.flag + " " + a.path.string() + " and " + b.flag + " " + b.path.string() + " both write " +
                 name + "; choose another folder");
      }
    }
  }
}

}  // namespace scoretrack::io
