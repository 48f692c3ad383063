#pragma once
// A subcommand: its CLI11 parser and what runs when it was given.

#include <CLI/CLI.hpp>

#include <functional>

namespace faultbench::app {

struct Command {
  CLI::App* parser = nullptr;
  std::function<int()> run;  // returns the process exit code
};

}  // namespace faultbench::app
