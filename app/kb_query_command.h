#pragma once
// `faultbench kb query FILE 'SPARQL' [--graph asserted|inferred|all]`: loads an ontology with
// its imports and SWRL rules (app/kb_loading.h), materialises it and answers a SELECT or ASK
// query over the asserted facts, the inferred ones or both.

#include <CLI/CLI.hpp>

#include "app/command.h"

namespace faultbench::app {

// Adds the `query` subcommand under the `kb` command.
Command add_kb_query_command(CLI::App& kb_parent);

}  // namespace faultbench::app
