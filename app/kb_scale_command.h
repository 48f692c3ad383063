#pragma once
// `faultbench kb scale`: the knowledge tier's reasoning time against ontology size.

#include <CLI/CLI.hpp>

#include "app/command.h"

namespace faultbench::app {

// Registers `scale` under the `kb` command.
Command add_kb_scale_command(CLI::App& kb);

}  // namespace faultbench::app
