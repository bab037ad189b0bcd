#pragma once
// Each subcommand lives in its own apps/cmd_<name>.cpp: it declares its flags on the CLI11 app and calls
// into the library. Errors propagate as exceptions to main(), which prints them once.
#include <CLI/CLI.hpp>

namespace scoretrack::app {

void add_track_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_persist_command(CLI::App& app);
void add_fuse_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_learn_update_command(CLI::App& app);
void add_tune_command(CLI::App& app);
void add_presets_command(CLI::App& app);
void add_completion_command(CLI::App& app);  // needs the other commands added first
void add_help_command(CLI::App& app);

}  // namespace scoretrack::app
