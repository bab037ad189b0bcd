#pragma once
// Command-line value checks with our own one-line messages. CLI11's range validators print their bounds
// as doubles ("[1 - 1.797e+308]") and accept fractions for integer options; these name the integer range.
#include <CLI/CLI.hpp>
#include <charconv>
#include <initializer_list>
#include <limits>
#include <string>
#include <system_error>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/threads.hpp"

namespace scoretrack::app {

// An integer option from `lo` to `hi` (inclusive); without `hi`, any value the option's type holds.
template <typename T>
CLI::Validator integer_in(T lo, T hi = std::numeric_limits<T>::max()) {
  const bool open = hi == std::numeric_limits<T>::max();
  const std::string range = open ? "an integer >= " + std::to_string(lo)
                                 : "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        T v{};
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ec != std::errc() || ptr != end || v < lo || v > hi)
          return "expected " + range + ", got '" + excerpt(text) + "'";
        return {};
      },
      open ? "INT>=" + std::to_string(lo) : "INT in " + std::to_string(lo) + ".." + std::to_string(hi));
}

// --threads / --jobs: 0 (the hardware threads) to kMaxThreads (core/threads.hpp).
inline CLI::Validator thread_count() {
  return integer_in<unsigned>(0, kMaxThreads);
}

// A real-valued option from `lo` to `hi` (inclusive).
inline CLI::Validator number_in(double lo, double hi) {
  const std::string range =
      "a number from " + excerpt(CLI::detail::to_string(lo)) + " to " + excerpt(CLI::detail::to_string(hi));
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ec != std::errc() || ptr != end || !(v >= lo && v <= hi))
          return "expected " + range + ", got '" + excerpt(text) + "'";
        return {};
      },
      "NUMBER in " + CLI::detail::to_string(lo) + ".." + CLI::detail::to_string(hi));
}

// No flag is accepted and then ignored: throws ConfigError "COMMAND: FLAG has no effect WHY" for the first
// of `flags` given on `cmd`.
inline void refuse_given(const CLI::App* cmd, std::initializer_list<const char*> flags,
                         const std::string& why) {
  for (const char* flag : flags)
    if (cmd->count(flag)) throw ConfigError(cmd->get_name() + ": " + flag + " has no effect " + why);
}

// Runs the last check of a config assembled from `--config NAME` and flags; its error names the config
// (a flag's own value errors name the flag's parameter already).
template <typename Check>
void check_assembled_config(const std::string& config_name, Check&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    if (config_name.empty()) throw;
    throw ConfigError("--config " + excerpt(config_name) + " with the options given: " + e.what());
  }
}

}  // namespace scoretrack::app
