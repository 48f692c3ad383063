// faultbench: a simulation-in-the-loop fault-injection test bench for mobile robots.
// The command line only parses arguments and calls the libraries.
// Exit codes: 0 success, 1 unexpected failure, 2 bad input (usage, files, keys).

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/campaign_command.h"
#include "app/command.h"
#include "app/command_line.h"
#include "app/diagnose_command.h"
#include "app/kb_command.h"
#include "app/kb_query_command.h"
#include "app/kb_scale_command.h"
#include "app/ml_command.h"
#include "app/run_command.h"
#include "app/train_command.h"
#include "base/build_info.h"
#include "base/error.h"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"faultbench: simulation-in-the-loop fault-injection test bench for mobile robots"};
  app.set_version_flag("--version",
                       "faultbench " + std::string(faultbench::base::faultbench_version()) +
                           " (source " + std::string(faultbench::base::source_commit()) + ")");
  app.require_subcommand(1);
  const std::vector<faultbench::app::Command> commands = {
      faultbench::app::add_run_command(app),
      faultbench::app::add_train_command(app),
      faultbench::app::add_campaign_command(app),
      faultbench::app::add_diagnose_command(app),
      faultbench::app::add_ml_command(app),
      faultbench::app::add_kb_command(
          app, {faultbench::app::add_kb_query_command, faultbench::app::add_kb_scale_command})};
  // A first word that is no command and no option: CLI11 would only say that a command is
  // required.
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      found |= sub->check_name(argv[1]);
      known.append(known.empty() ? "" : ", ").append(sub->get_name());
    }
    if (!found) {
      std::cerr << "faultbench: error: unknown command '" << argv[1] << "' (the commands: " << known
                << "; faultbench --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  for (const auto& command : commands) {
    if (command.parser->parsed()) return command.run();
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  faultbench::app::set_command_line(argc, argv);
  try {
    return run(argc, argv);
  } catch (const faultbench::base::InputError& e) {
    std::cerr << "faultbench: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "faultbench: unexpected failure: " << e.what() << '\n';
    return 1;
  } catch (...) {
    std::cerr << "faultbench: unexpected failure\n";
    return 1;
  }
}
