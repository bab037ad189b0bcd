// Placeholder until the persist subcommand lands; it fails loudly rather than pretending to work.
#include "commands.hpp"
#include "scoretrack/core/error.hpp"

namespace scoretrack::app {

void add_persist_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("persist", "(not yet available)");
  cmd->allow_extras();
  cmd->callback([] { throw Error("'persist' is not implemented yet"); });
}

}  // namespace scoretrack::app
