#pragma once
// Library errors: thrown with enough context (file, sample token, box index or byte offset) that the
// one-line message printed by the CLI is actionable on its own.
#include <stdexcept>
#include <string>
#include <string_view>

namespace scoretrack {

// Joins message parts. (Also sidesteps GCC 12's false -Wrestrict on chains of std::string operator+.)
template <typename... Parts>
std::string concat(const Parts&... parts) {
  std::string s;
  (s.append(std::string_view(parts)), ...);
  return s;
}

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input data: the message names the file and the place inside it (kept apart too, for bindings).
class InputError : public Error {
 public:
  InputError(const std::string& file, const std::string& place, const std::string& what)
      : Error(file + (place.empty() ? "" : ": " + place) + ": " + what), file_(file), place_(place) {}
  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }

 private:
  std::string file_;
  std::string place_;
};

// Invalid parameters (config files, flags, grids).
class ConfigError : public Error {
 public:
  using Error::Error;
};

}  // namespace scoretrack
