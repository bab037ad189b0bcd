// Placeholder until the sweep subcommand lands; it fails loudly rather than pretending to work.
#include "commands.hpp"
#include "scoretrack/core/error.hpp"

namespace scoretrack::app {

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "(not yet available)");
  cmd->allow_extras();
  cmd->callback([] { throw Error("'sweep' is not implemented yet"); });
}

}  // namespace scoretrack::app
