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

std::vector<std::string> external_diagnoser_problems(scenarios::DiagnoserPanel& panel) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < panel.size(); ++i) {
    const auto* external = dynamic_cast<const diagnosis::ExternalDiagnoser*>(&panel.diagnoser(i));
    if (external == nullptr) continue;
    const diagnosis::ExternalDiagnoserProblems& p = external->problems();
    out.insert(out.end(), p.notes.begin(), p.notes.end());
    if (p.bad_answers > 0 || p.unanswered_ticks > 0) {
      out.push_back(std::string(external->name()) + ": " + std::to_string(p.bad_answers) +
                    " bad answers, " + std::to_string(p.unanswered_ticks) +
                    " ticks unanswered after it ended; each such tick scored as Normal");
    }
  }
  return out;
}

}  // namespace faultbench::app
