#pragma once
// `faultbench kb`: the knowledge tier — reason over an ontology with its SWRL rules, check its
// consistency, run Experiment One (glass).

#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

#include "app/command.h"

namespace faultbench::app {

// Registers one more `kb` subcommand (e.g. query, scale) on the kb parent, returning it.
using KbSubcommandAdder = std::function<Command(CLI::App& kb)>;

// Adds `kb` with its subcommands reason, check and glass, and those `more` adds. The returned
// command runs whichever kb subcommand was given.
Command add_kb_command(CLI::App& app, const std::vector<KbSubcommandAdder>& more = {});

}  // namespace faultbench::app
