#pragma once
// `faultbench kb query FILE 'SPARQL'`: loads an ontology, materialises it and answers a SELECT
// or ASK query over the asserted and inferred facts.

#include <CLI/CLI.hpp>

#include "app/command.h"

namespace faultbench::app {

// Adds the `query` subcommand under the `kb` command.
Command add_kb_query_command(CLI::App& kb_parent);

}  // namespace faultbench::app
