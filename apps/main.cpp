#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>

#include "command_names.hpp"
#include "commands.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/core/version.hpp"
#include "signal_handling.hpp"

int main(int argc, char** argv) {
  using scoretrack::build_info;
  using scoretrack::BuildInfo;
  // Before any thread starts, so that every thread inherits the blocked signals. (Even its one thread may
  // not start on a loaded machine: a line, not std::terminate.)
  std::optional<scoretrack::app::SignalHandling> signals;
  try {
    signals.emplace();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[error] %s\n", e.what());
    return 1;
  }
  CLI::App app{"scoretrack: fast nuScenes-style 3D multi-object tracking and its evaluation"};
  app.require_subcommand(1);
  app.fallthrough();  // -v/-q also after the subcommand
  bool verbose = false;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "Debug logging")->configurable(false);
  app.add_flag("-q,--quiet", quiet, "Only warnings and errors")->configurable(false);
  const BuildInfo build = build_info();
  app.set_version_flag("-V,--version", fmt::format("scoretrack {} (commit {}, {} build; {})", build.version,
                                                   build.commit, build.build_type, build.dependencies));

  scoretrack::app::add_track_command(app);
  scoretrack::app::add_eval_command(app);
  scoretrack::app::add_simulate_command(app);
  scoretrack::app::add_sweep_command(app);
  scoretrack::app::add_persist_command(app);
  scoretrack::app::add_fuse_command(app);
  scoretrack::app::add_compare_command(app);
  scoretrack::app::add_render_command(app);
  scoretrack::app::add_learn_update_command(app);
  scoretrack::app::add_tune_command(app);
  scoretrack::app::add_presets_command(app);
  scoretrack::app::add_completion_command(app);
  scoretrack::app::add_help_command(app);

  // Logging goes to stderr so that stdout stays usable for tables and --dump-config.
  auto logger = spdlog::stderr_color_mt("scoretrack");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^[%l]%$ %v");
  app.parse_complete_callback([&] {
    spdlog::set_level(verbose ? spdlog::level::debug : quiet ? spdlog::level::warn : spdlog::level::info);
  });

  // A signal makes the run stop where it is; every temporary file is gone by the time main() returns.
  const auto interrupted = [] {
    const int s = scoretrack::interrupt_signal();
    spdlog::error("interrupted by SIG{}: stopped, temporary files removed", sigabbrev_np(s));
    return 128 + s;
  };
  try {
    scoretrack::app::check_version_alone(app, argc, argv);
    // A mistyped command is named, with the nearest real one (CLI11 would say "A subcommand is required").
    if (const std::string command = scoretrack::app::command_argument(argc, argv); !command.empty())
      scoretrack::app::check_command_name(app, command);
    app.parse(argc, argv);
  } catch (const scoretrack::Interrupted&) {
    return interrupted();
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every command-line mistake is "bad parameters" (2), on one line.
    if (e.get_exit_code() == 0) return app.exit(e);
    spdlog::error("{} (see --help)", e.what());
    return 2;
  } catch (const scoretrack::InputError& e) {
    spdlog::error("{}", e.what());
    return 3;
  } catch (const scoretrack::ConfigError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    if (scoretrack::interrupt_signal()) return interrupted();
    return 1;
  }
  // A signal that came too late for any loop to notice still decides the exit code.
  if (scoretrack::interrupt_signal()) return interrupted();
  return 0;
}
