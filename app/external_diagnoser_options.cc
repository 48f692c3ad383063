#include "app/external_diagnoser_options.h"

#include "diagnosis/external_diagnoser.h"

namespace faultbench::app {

void add_external_diagnoser_options(CLI::App& cmd, ExternalDiagnoserArguments& args) {
  cmd.add_option("--diagnoser-cmd", args.command,
                 "Also run this command (by /bin/sh) as a diagnoser, scored beside the others: "
                 "telemetry as JSON lines on its stdin, a {\"tick\": T} line every 0.1 s, one "
                 "JSON answer per tick on its stdout (docs/diagnosis.md#your-own-diagnoser)")
      ->type_name("COMMAND");
  cmd.add_option("--diagnoser-name", args.name, "Its name in the diagnoses and scores")
      ->capture_default_str();
  cmd.add_option("--diagnoser-timeout", args.timeout_s,
                 "Wall seconds it may take to answer a tick before it counts as hung")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 3600.0));
}

std::unique_ptr<diagnosis::Diagnoser> make_external_diagnoser(
    const ExternalDiagnoserArguments& args) {
  if (args.command.empty()) return nullptr;
  diagnosis::ExternalDiagnoserOptions options;
  options.command = args.command;
  options.name = args.name;
  options.answer_timeout_s = args.timeout_s;
  return std::make_unique<diagnosis::ExternalDiagnoser>(options);
}

}  // namespace faultbench::app
