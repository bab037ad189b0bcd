#pragma once
// Naming the subcommand the user meant: the nearest real command to a mistyped one.
#include <CLI/CLI.hpp>
#include <string>

namespace scoretrack::app {

// The first argument that is not a global flag (-v, -q, ...): the subcommand's name, or "" if none.
std::string command_argument(int argc, char** argv);

// Throws ConfigError when -V/--version is given with anything else: CLI11 prints the version as soon as
// it meets the flag and drops the rest, so `scoretrack --version track ...` would do nothing, exit 0.
void check_version_alone(const CLI::App& app, int argc, char** argv);

// Throws ConfigError "unknown command 'trak'; did you mean 'track'? ..." when `name` is not a
// subcommand of `app`.
void check_command_name(const CLI::App& app, const std::string& name);

}  // namespace scoretrack::app
