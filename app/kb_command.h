#pragma once
// `faultbench kb`: the knowledge tier's commands.

#include <CLI/CLI.hpp>

#include "app/command.h"

namespace faultbench::app {

// Adds the `kb` subcommand and its subcommands to the command line.
Command add_kb_command(CLI::App& app);

}  // namespace faultbench::app
