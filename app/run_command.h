#pragma once
// `faultbench run`: runs scenarios headless and prints what happened.

#include <CLI/CLI.hpp>

#include "app/command.h"

namespace faultbench::app {

// Adds the `run` subcommand to the command line.
Command add_run_command(CLI::App& app);

}  // namespace faultbench::app
