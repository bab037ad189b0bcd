// Placeholder until the simulate subcommand lands; it fails loudly rather than pretending to work.
#include "commands.hpp"
#include "scoretrack/core/error.hpp"

namespace scoretrack::app {

void add_simulate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("simulate", "(not yet available)");
  cmd->allow_extras();
  cmd->callback([] { throw Error("'simulate' is not implemented yet"); });
}

}  // namespace scoretrack::app
