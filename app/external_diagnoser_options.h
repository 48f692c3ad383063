#pragma once
// The command-line options of an external diagnoser (diagnosis/external_diagnoser.h), shared
// by `run` and `diagnose`: --diagnoser-cmd, --diagnoser-name, --diagnoser-timeout.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "diagnosis/diagnoser.h"

namespace faultbench::app {

struct ExternalDiagnoserArguments {
  std::string command;  // empty: none
  std::string name = "external";
  double timeout_s = 10.0;
};

void add_external_diagnoser_options(CLI::App& cmd, ExternalDiagnoserArguments& args);

// The diagnoser the options name; null when no command was given.
std::unique_ptr<diagnosis::Diagnoser> make_external_diagnoser(
    const ExternalDiagnoserArguments& args);

}  // namespace faultbench::app
