#include "app/diagnose_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "app/external_diagnoser_options.h"
#include "base/error.h"
#include "base/sim_time.h"
#include "base/strings.h"
#include "diagnosis/diagnosers.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/telemetry_run.h"
#include "robots/telemetry_csv.h"
#include "robots/telemetry_csv_reader.h"
#include "scenarios/campaign_evaluation.h"

namespace faultbench::app {

namespace {

struct DiagnoseArguments {
  std::string run_dir;
  std::string model;
  std::vector<std::string> allow_missing;  // topics the model reads that the run may lack
  std::vector<std::string> remaps;         // FROM:=TO, as ROS remaps
  bool json = false;
  ExternalDiagnoserArguments external;
};

// Stamps from this time on (2001-09-09) are read as UNIX time, a real robot's; a simulated run's
// clock starts at 0.
constexpr std::int64_t kEpochStampNs = 1'000'000'000LL * 1'000'000'000LL;

// Checks that the directory holds telemetry and every topic the model reads (or one the user
// allows to be missing); returns the notes to print: files skipped, topics allowed missing.
std::vector<std::string> check_recorded_run(const DiagnoseArguments& args,
                                            const robots::TopicRemap& remap,
                                            const diagnosis::ModelBundle* bundle) {
  const diagnosis::RecordedRunContents contents =
      diagnosis::inspect_recorded_run(args.run_dir, remap);
  std::error_code unreadable;
  const bool bag = !std::filesystem::is_directory(args.run_dir, unreadable);
  std::vector<std::string> notes;
  for (const std::string& n : contents.notes)
    notes.push_back(args.run_dir + (bag ? ": " : "/") + n);
  // The skipped files explain an error below, so they are printed before it.
  const auto refuse = [&notes](const std::string& message) {
    for (const std::string& n : notes) std::cerr << "faultbench: note: " << n << '\n';
    throw base::InputError(message);
  };
  if (contents.topics.empty()) {
    refuse(args.run_dir +
           (bag ? ": no telemetry: no topic of the bag is one faultbench reads (docs/telemetry.md; "
                  "--remap FROM:=TO reads a topic under another name)"
                : ": no telemetry: no file is a known topic's CSV (a topic's file is its name with "
                  "'/' as '-': imu/data is imu-data.csv)"));
  }
  const std::set<std::string> allowed(args.allow_missing.begin(), args.allow_missing.end());
  for (const std::string& t : allowed) {
    if (!robots::topic_prototype(t)) {
      throw base::InputError("--allow-missing " + t + ": not a topic faultbench reads");
    }
  }
  std::vector<std::string> missing;
  if (bundle == nullptr) return notes;  // an external diagnoser reads what there is
  for (const std::string& topic : diagnosis::feature_topics(bundle->feature_set)) {
    if (contents.topics.count(topic)) continue;
    if (allowed.count(topic)) {
      notes.push_back("diagnosing without " + topic + " (--allow-missing): its features are " +
                      "missing throughout");
      continue;
    }
    missing.push_back(topic + " (" + contents.recorded_names.at(topic) + ")");
  }
  if (!missing.empty()) {
    refuse(args.run_dir + ": the model reads " + (missing.size() == 1 ? "a topic" : "topics") +
           " the run lacks: " + base::join(missing, ", ") +
           "; give --allow-missing TOPIC for each to diagnose without it" +
           (bag ? ", or --remap TOPIC:=/NAME where the bag has it under another name" : ""));
  }
  return notes;
}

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
  if (args.model.empty() && args.external.command.empty())
    throw base::InputError("diagnose: give --model MODELDIR, --diagnoser-cmd COMMAND or both");
  std::optional<diagnosis::ModelBundle> bundle;
  if (!args.model.empty()) bundle = diagnosis::load_model_bundle(args.model);
  const robots::TopicRemap remap = robots::parse_topic_remaps(args.remaps);
  std::vector<std::string> notes = check_recorded_run(args, remap, bundle ? &*bundle : nullptr);
  std::vector<std::unique_ptr<diagnosis::Diagnoser>> diagnosers;
  if (bundle) diagnosers = diagnosis::make_diagnosers(*bundle);
  if (auto external = make_external_diagnoser(args.external))
    diagnosers.push_back(std::move(external));
  scenarios::DiagnoserPanel panel(std::move(diagnosers), false);
  const diagnosis::ReplayedSpan span = scenarios::diagnose_recorded_run(args.run_dir, panel, remap);
  for (const std::string& p : panel.problems()) notes.push_back(p);
  if (span.skipped > 0) {
    char first[64];
    std::snprintf(first, sizeof first, "%.3f s", base::seconds(span.first_skipped_ns));
    notes.push_back(std::to_string(span.skipped) + " message" + (span.skipped == 1 ? "" : "s") +
                    " stamped more than an hour after all before (the first at " + first +
                    ") left out as corrupt stamps, or a second log joined on");
  }
  // A real robot's stamps are UNIX time: its diagnoses are shown from the first message.
  const std::int64_t origin_ns = span.first_ns >= kEpochStampNs ? span.first_ns : 0;
  if (origin_ns != 0) {
    notes.push_back("stamps are UNIX time; times are from the first message, at " +
                    base::utc_text(origin_ns));
  }
  for (const std::string& n : notes) std::cerr << "faultbench: note: " << n << '\n';
  const std::optional<diagnosis::RunGroundTruth> truth =
      diagnosis::recorded_ground_truth(args.run_dir);

  std::optional<diagnosis::GroundTruth> scored;
  if (truth) scored = diagnosis::case_ground_truth(*truth);
  nlohmann::json out = {
      {"run", args.run_dir},
      {"model", args.model.empty() ? nlohmann::json() : nlohmann::json(args.model)},
      {"diagnoser_command",
       args.external.command.empty() ? nlohmann::json() : nlohmann::json(args.external.command)},
      {"notes", notes},
      {"time_origin_ns", origin_ns},
      {"diagnosers", nlohmann::json::array()}};
  for (std::size_t i = 0; i < panel.size(); ++i) {
    const auto& events = panel.events(i);
    nlohmann::json changes = nlohmann::json::array();
    for (std::size_t k = 0; k < events.size(); ++k) {
      if (k > 0 && !differs(events[k - 1], events[k])) continue;
      diagnosis::DiagnosisEvent shown = events[k];
      shown.time -= base::seconds(origin_ns);
      changes.push_back(event_json(shown));
      if (!args.json) std::cout << diagnosis_line(shown) << '\n';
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
      "Replay a recorded run (its CSV directory or a ROS 1 bag) through a model's diagnosers; "
      "scored against run.json when present");
  cmd->add_option("recording", args->run_dir,
                  "Recorded run: a directory of topic CSVs, or a ROS 1 bag (a run's run.bag is "
                  "scored against the run.json beside it)")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--model", args->model,
                  "Model directory (faultbench train): its four diagnosers (--model, "
                  "--diagnoser-cmd or both)");
  cmd->add_option("--allow-missing", args->allow_missing,
                  "A topic the model reads that the run may lack (its features are then missing); "
                  "repeat for several")
      ->type_name("TOPIC");
  cmd->add_option("--remap", args->remaps,
                  "Read a topic under another recorded name, as ROS remaps: "
                  "/odometry/filtered:=/odom reads odometry/filtered from the bag's /odom (or "
                  "odom.csv); repeat for several")
      ->type_name("FROM:=TO");
  cmd->add_flag("--json", args->json, "Print the diagnoses and scores as JSON");
  add_external_diagnoser_options(*cmd, args->external);
  return {cmd, [args]() { return diagnose(*args); }};
}

}  // namespace faultbench::app
