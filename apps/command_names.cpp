#include "command_names.hpp"

#include <algorithm>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"

namespace scoretrack::app {
namespace {

// Levenshtein distance (commands are a few letters long).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string command_argument(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") return i + 1 < argc ? argv[i + 1] : "";
    if (!a.starts_with("-")) return a;
  }
  return "";
}

void check_version_alone(const CLI::App& app, int argc, char** argv) {
  if (argc <= 2) return;
  const CLI::App* command = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") return;
    if (!a.starts_with("-")) {
      if (!command)
        for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
          if (sub->get_name() == a) command = sub;
      continue;
    }
    // After a command, --version is the database folder of the commands that have one; -V and the
    // --version of the others reach the global flag (fallthrough).
    if (a != "-V" && a != "--version") continue;
    if (a == "--version" && command && command->get_option_no_throw("--version")) continue;
    const std::string other = argv[i == 1 ? 2 : 1];
    throw ConfigError(a + " takes no command or other argument (got " + in_quotes(other) +
                      "); run scoretrack " + a + " alone");
  }
}

void check_command_name(const CLI::App& app, const std::string& name) {
  std::string best;
  std::size_t best_distance = 0;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == name) return;
    const std::size_t d = edit_distance(name, sub->get_name());
    if (best.empty() || d < best_distance) {
      best = sub->get_name();
      best_distance = d;
    }
  }
  std::string message = "unknown command '" + excerpt(name) + "'";
  // A suggestion only when it is plausibly a typo: at most a third of the letters differ.
  if (!best.empty() && best_distance * 3 <= std::max(name.size(), best.size()))
    message += "; did you mean '" + best + "'?";
  throw ConfigError(message + " (scoretrack help lists the commands)");
}

}  // namespace scoretrack::app
