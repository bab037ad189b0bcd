#pragma once
// What a build is: `scoretrack --version` and scoretrack.__version__ print it.
#include <string_view>

namespace scoretrack {

struct BuildInfo {
  std::string_view version;       // the project's version (CMakeLists.txt)
  std::string_view commit;        // git commit, "-modified" with uncommitted changes; "unknown" outside git
  std::string_view build_type;    // Release, RelWithDebInfo, ...
  std::string_view dependencies;  // "simdjson 3.0.1, nlohmann-json 3.11.2, ..."
};

BuildInfo build_info();  // generated at build time (cmake/version_info.cmake)

}  // namespace scoretrack
