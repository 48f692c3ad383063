#pragma once
// `faultbench ml`: evaluate classifiers as Weka does, print the J48 tree, train and apply models.

#include <CLI/CLI.hpp>

#include "app/command.h"

namespace faultbench::app {

// Adds the `ml` subcommand (evaluate, tree, train, predict) to the command line.
Command add_ml_command(CLI::App& app);

}  // namespace faultbench::app
