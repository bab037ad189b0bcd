#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/presets.hpp"

namespace scoretrack::app {
namespace {

void run_presets(const std::string& name) {
  if (!name.empty()) {
    for (const auto& p : builtin_presets()) {
      if (p.name == name) {
        std::cout << p.text;
        return;
      }
    }
    throw ConfigError("presets: no preset named '" + excerpt(name) + "' (scoretrack presets lists them)");
  }
  std::size_t width = 0;
  for (const auto& p : builtin_presets()) width = std::max(width, p.name.size());
  for (const auto& p : builtin_presets()) {
    const std::string kind(preset_kind_name(p.kind));
    std::printf("%-*s  %-10s  %s\n", static_cast<int>(width), std::string(p.name).c_str(), kind.c_str(),
                preset_description(p).c_str());
  }
}

}  // namespace

void add_presets_command(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "presets",
      "List the built-in configs (the files of configs/, taken by name by every --config); with NAME, print "
      "that preset's JSON");
  cmd->add_option("name", *name, "A preset to print");
  cmd->callback([name] { run_presets(*name); });
}

}  // namespace scoretrack::app
