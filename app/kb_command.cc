#include "app/kb_command.h"

#include <vector>

#include "app/kb_query_command.h"

namespace faultbench::app {

Command add_kb_command(CLI::App& app) {
  CLI::App* kb = app.add_subcommand("kb", "Knowledge tier: ontologies, reasoning, SPARQL");
  kb->require_subcommand(1);
  const std::vector<Command> commands = {add_kb_query_command(*kb)};
  return {kb, [commands]() {
            for (const Command& command : commands) {
              if (command.parser->parsed()) return command.run();
            }
            return 2;
          }};
}

}  // namespace faultbench::app
