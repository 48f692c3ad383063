#include "app/diagnose_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "diagnosis/diagnosers.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/telemetry_run.h"
#include "scenarios/campaign_evaluation.h"

namespace faultbench::app {

namespace {

struct DiagnoseArguments {
  std::string run_dir;
  std::string model;
  bool json = false;
};

nlohmann::json event_json(const diagnosis::DiagnosisEvent& e) {
  return {{"time_s", e.time},
          {"diagnoser", e.diagnoser},
          {"fault_class", e.fault_class},
          {"component", e.component},
          {"action", std::string(diagnosis::action_name(e.action))},
          {"confidence", e.confidence},
          {"intermittent", e.intermittent},
          {"cause_chain", e.cause_chain},
          {"rules", e.rules},
          {"facts", e.facts}};
}

bool differs(const diagnosis::DiagnosisEvent& a, const diagnosis::DiagnosisEvent& b) {
  return a.fault_class != b.fault_class || a.component != b.component || a.action != b.action;
}

int diagnose(const DiagnoseArguments& args) {
  const diagnosis::ModelBundle bundle = diagnosis::load_model_bundle(args.model);
  scenarios::DiagnoserPanel panel(diagnosis::make_diagnosers(bundle), false);
  scenarios::diagnose_recorded_run(args.run_dir, panel);
  std::optional<diagnosis::RunGroundTruth> truth;
  if (std::filesystem::exists(std::filesystem::path(args.run_dir) / "run.json"))
    truth = diagnosis::read_ground_truth(args.run_dir);

  std::optional<diagnosis::GroundTruth> scored;
  if (truth) scored = diagnosis::case_ground_truth(*truth);
  nlohmann::json out = {
      {"run", args.run_dir}, {"model", args.model}, {"diagnosers", nlohmann::json::array()}};
  for (std::size_t i = 0; i < panel.size(); ++i) {
    const auto& events = panel.events(i);
    nlohmann::json changes = nlohmann::json::array();
    for (std::size_t k = 0; k < events.size(); ++k) {
      if (k > 0 && !differs(events[k - 1], events[k])) continue;
      changes.push_back(event_json(events[k]));
      if (!args.json) std::cout << diagnosis_line(events[k]) << '\n';
    }
    nlohmann::json d = {{"name", std::string(panel.diagnoser(i).name())},
                        {"ticks", events.size()},
                        {"changes", changes}};
    if (scored) {
      const diagnosis::RunScore s = diagnosis::score_run(*scored, panel.diagnoser(i).name(), events,
                                                         panel.diagnoser(i).tick_times());
      d["score"] = {
          {"detected", s.detected},
          {"latency_s", s.detected ? nlohmann::json(s.latency_s) : nlohmann::json()},
          {"isolated", s.isolated},
          {"diagnosed_class", s.diagnosed_class},
          {"false_alarms", s.false_alarms},
          {"correct_time_fraction",
           s.correct_time_fraction ? nlohmann::json(*s.correct_time_fraction) : nlohmann::json()},
          {"class_changes", s.class_changes},
          {"wrong_class_episodes", s.wrong_class_episodes},
          {"tick_cpu_p99_s", s.tick_cpu ? nlohmann::json(s.tick_cpu->p99) : nlohmann::json()},
          {"tick_wall_p99_s", s.tick_wall ? nlohmann::json(s.tick_wall->p99) : nlohmann::json()}};
      if (!args.json) {
        std::printf("score  %-12s case %s: %s%s, isolated %s, diagnosed %s, false alarms %d\n",
                    std::string(panel.diagnoser(i).name()).c_str(), scored->case_name.c_str(),
                    scored->faulty() ? (s.detected ? "detected" : "missed") : "fault-free",
                    s.detected ? (", latency " + std::to_string(s.latency_s) + " s").c_str() : "",
                    s.isolated ? "yes" : "no", s.diagnosed_class.c_str(), s.false_alarms);
      }
    }
    out["diagnosers"].push_back(d);
  }
  if (args.json) std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace

std::string diagnosis_line(const diagnosis::DiagnosisEvent& e) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%9.3f s  %-12s %-24s %-18s %-28s %.2f%s", e.time,
                e.diagnoser.c_str(), e.fault_class.c_str(),
                e.component.empty() ? "-" : e.component.c_str(),
                std::string(diagnosis::action_name(e.action)).c_str(), e.confidence,
                e.intermittent ? "  intermittent" : "");
  return buf;
}

Command add_diagnose_command(CLI::App& app) {
  auto args = std::make_shared<DiagnoseArguments>();
  CLI::App* cmd = app.add_subcommand(
      "diagnose",
      "Replay a recorded run (its CSV directory) through a model's diagnosers; scored against "
      "run.json when present");
  cmd->add_option("csvdir", args->run_dir, "Recorded run directory (topic CSVs)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--model", args->model, "Model directory (faultbench train)")->required();
  cmd->add_flag("--json", args->json, "Print the diagnoses and scores as JSON");
  return {cmd, [args]() { return diagnose(*args); }};
}

}  // namespace faultbench::app
