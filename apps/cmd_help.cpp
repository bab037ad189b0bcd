#include <iostream>
#include <memory>

#include "command_names.hpp"
#include "commands.hpp"

namespace scoretrack::app {

void add_help_command(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("help", "Show the commands, or with COMMAND, that command's options");
  cmd->add_option("command", *name, "A command");
  cmd->callback([&app, name] {
    if (name->empty()) {
      // Not app.help(): with a subcommand selected (this one), CLI11 prints that subcommand's help.
      std::cout << app.get_formatter()->make_help(&app, "scoretrack", CLI::AppFormatMode::Normal);
      return;
    }
    check_command_name(app, *name);
    std::cout << app.get_subcommand(*name)->help("scoretrack");
  });
}

}  // namespace scoretrack::app
