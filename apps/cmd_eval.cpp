// Placeholder until the eval subcommand lands; it fails loudly rather than pretending to work.
#include "commands.hpp"
#include "scoretrack/core/error.hpp"

namespace scoretrack::app {

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "(not yet available)");
  cmd->allow_extras();
  cmd->callback([] { throw Error("'eval' is not implemented yet"); });
}

}  // namespace scoretrack::app
