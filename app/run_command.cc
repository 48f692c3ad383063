#include "app/run_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/command_line.h"
#include "app/data_files.h"
#include "app/diagnose_command.h"
#include "app/external_diagnoser_options.h"
#include "app/number_options.h"
#include "base/number_text.h"
#include "base/sim_time.h"
#include "diagnosis/diagnosers.h"
#include "diagnosis/model_directory.h"
#include "scenarios/campaign_evaluation.h"
#include "scenarios/run_renders.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::app {

namespace {

struct RunArguments {
  std::vector<std::string> scenarios;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration;
  bool no_telemetry = false;
  bool no_bag = false;
  bool quiet = false;
  bool no_render = false;
  bool video = false;
  std::string model;
  ExternalDiagnoserArguments external;
};

scenarios::ProgressCallback progress_printer(const std::string& name, bool quiet) {
  if (quiet) return {};
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  return [name, tty](double done, double total) {
    const int percent = static_cast<int>(100.0 * done / total);
    if (tty) {
      std::fprintf(stderr, "\r[%s] %6.1f / %.1f s simulated (%3d%%)", name.c_str(), done, total,
                   percent);
      std::fflush(stderr);
    } else if (static_cast<long>(done) % 60 == 0) {
      std::fprintf(stderr, "[%s] %.0f / %.0f s simulated (%d%%)\n", name.c_str(), done, total,
                   percent);
    }
  };
}

void print_summary(const scenarios::RunSummary& s) {
  std::cout << "scenario      " << s.scenario << " (seed " << s.seed << ")\n";
  std::cout << "simulated     " << base::fixed(s.simulated_seconds, 1) << " s in "
            << base::fixed(s.wall_seconds, 2) << " s wall (" << base::fixed(s.real_time_factor(), 0)
            << "x real time)\n";
  std::cout << "laps          " << s.laps << " completed, " << s.goals_aborted
            << " goals aborted\n";
  int lap = 0;
  for (const auto& a : s.arrivals) {
    if (a.lap != lap) {
      lap = a.lap;
      std::cout << (lap == 1 ? "waypoints     " : "\n              ") << "lap " << lap << ":";
    }
    std::cout << ' ' << a.waypoint << ' ' << base::fixed(a.time, 2) << " s";
  }
  if (lap != 0) std::cout << '\n';
  std::cout << "localisation  error mean " << base::fixed(s.localisation_error_mean, 3)
            << " m, max " << base::fixed(s.localisation_error_max, 3) << " m";
  if (!s.faults.empty()) {
    std::cout << " (before fault " << base::fixed(s.localisation_error_mean_before_fault, 3)
              << " m, after " << base::fixed(s.localisation_error_mean_after_fault, 3) << " m)";
  }
  std::cout << '\n';
  for (const auto& f : s.faults) {
    std::cout << "fault         " << f.type << " (" << f.label << ") onset "
              << (f.onset ? base::fixed(*f.onset, 3) + " s" : std::string("not reached"));
    if (f.injected && (!f.onset || *f.onset != *f.injected)) {
      std::cout << " (injected " << base::fixed(*f.injected, 3) << " s)";
    }
    if (f.end) std::cout << ", ends " << base::fixed(*f.end, 3) << " s";
    std::cout << '\n';
  }
  if (s.faults.empty()) std::cout << "fault         none (base case)\n";
  if (s.output_dir.empty()) {
    std::cout << "output        none: without --out DIR no telemetry, run.json or report is "
                 "written\n";
  } else {
    std::cout << "output        " << s.output_dir << '\n';
  }
  for (const std::string& note : s.notes) std::cout << "note          " << note << '\n';
}

void print_table(const std::vector<scenarios::RunSummary>& runs) {
  std::printf("\n%-26s %5s %8s %8s %10s %10s %10s %7s\n", "scenario", "laps", "aborted", "onset_s",
              "loc_mean_m", "loc_max_m", "after_m", "rtf");
  for (const auto& s : runs) {
    std::string onset = "-";
    if (!s.faults.empty() && s.faults[0].onset) onset = base::fixed(*s.faults[0].onset, 2);
    std::printf("%-26s %5d %8d %8s %10.3f %10.3f %10.3f %6.0fx\n", s.scenario.c_str(), s.laps,
                s.goals_aborted, onset.c_str(), s.localisation_error_mean, s.localisation_error_max,
                s.localisation_error_mean_after_fault, s.real_time_factor());
  }
}

// Each diagnoser's events and score on the run just made, against its ground truth, printed.
scenarios::RunDiagnoses score_and_print(const scenarios::ScenarioSpec& spec,
                                        const scenarios::RunSummary& summary,
                                        scenarios::DiagnoserPanel& panel) {
  panel.finish(base::nanoseconds(spec.mission.duration));
  const diagnosis::GroundTruth truth = scenarios::run_ground_truth(spec, summary);
  scenarios::RunDiagnoses out;
  for (std::size_t i = 0; i < panel.size(); ++i) {
    diagnosis::RunScore s = diagnosis::score_run(truth, panel.diagnoser(i).name(), panel.events(i),
                                                 panel.diagnoser(i).tick_times());
    if (i == 0 && panel.in_the_loop())
      s.loop = scenarios::closed_loop(truth, summary, panel.events(0));
    out.events.push_back(panel.events(i));
    out.scores.push_back(s);
    std::cout << "diagnoser     " << panel.diagnoser(i).name() << ": "
              << (truth.faulty()
                      ? (s.detected ? "detected, latency " + base::fixed(s.latency_s, 2) + " s"
                                    : std::string("missed"))
                      : std::string("fault-free run"))
              << (s.isolated ? ", isolated" : "") << ", diagnosed " << s.diagnosed_class
              << ", false alarms " << s.false_alarms;
    if (s.correct_time_fraction) {
      std::cout << ", correct " << base::fixed(*s.correct_time_fraction * 100.0, 1) << " % of "
                << base::fixed(s.scored_s, 1) << " s";
    }
    if (s.class_changes_per_minute) {
      std::cout << ", " << base::fixed(*s.class_changes_per_minute, 1) << " changes/min";
    }
    if (s.tick_cpu)
      std::cout << ", tick CPU p99 " << base::fixed(s.tick_cpu->p99 * 1e3, 3) << " ms";
    std::cout << '\n';
    if (s.loop.in_the_loop) {
      int achieved = 0;
      for (const diagnosis::ActionOutcome& a : s.loop.actions) achieved += a.achieved ? 1 : 0;
      std::cout << "closed loop   " << s.loop.actions.size() << " actions sent (" << achieved
                << " achieved their goal), " << s.loop.actions_after_onset
                << " after the onset; mission ended " << s.loop.end_state << '\n';
    }
  }
  return out;
}

int run(const RunArguments& args) {
  // Load everything first: a bad file fails before any run starts.
  std::vector<scenarios::ScenarioSpec> specs;
  for (const std::string& path : args.scenarios) {
    specs.push_back(scenarios::load_scenario(path));
    if (args.seed) specs.back().world.seed = *args.seed;
    if (args.duration) specs.back().mission.duration = *args.duration;
    if (args.no_telemetry) specs.back().outputs.telemetry = specs.back().outputs.bag = false;
    if (args.no_bag) specs.back().outputs.bag = false;
  }
  std::optional<diagnosis::ModelBundle> bundle;
  if (!args.model.empty()) {
    bundle = diagnosis::load_model_bundle(args.model);
    diagnosis::make_diagnosers(*bundle);  // a model they cannot use fails before any run
  }
  std::vector<scenarios::RunSummary> runs;
  for (const scenarios::ScenarioSpec& spec : specs) {
    scenarios::RunOptions options;
    std::unique_ptr<scenarios::DiagnoserPanel> panel;
    std::vector<std::unique_ptr<diagnosis::Diagnoser>> diagnosers;
    if (bundle) diagnosers = diagnosis::make_diagnosers(*bundle);
    // Beside two_tier it watches; alone it is the one in the loop.
    if (auto external = make_external_diagnoser(args.external))
      diagnosers.push_back(std::move(external));
    if (!diagnosers.empty()) {
      panel = std::make_unique<scenarios::DiagnoserPanel>(std::move(diagnosers));
      panel->on_change([&args](const diagnosis::DiagnosisEvent& e) {
        if (!args.quiet && ::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
        std::cout << diagnosis_line(e) << '\n';
      });
      options.supervisor = panel.get();
    }
    if (!args.out.empty()) {
      options.output_dir = specs.size() == 1 ? args.out : args.out + "/" + spec.name;
    }
    options.progress = progress_printer(spec.name, args.quiet);
    options.provenance.command_line = command_line();
    options.provenance.diagnoser_command = args.external.command;
    if (bundle) {
      options.provenance.model_dir =
          std::filesystem::absolute(args.model).lexically_normal().string();
      options.provenance.model_sha256 = diagnosis::model_fingerprint(args.model);
    }
    runs.push_back(scenarios::run_scenario(spec, options));
    if (!args.quiet && ::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
    if (specs.size() > 1) std::cout << '\n';
    print_summary(runs.back());
    scenarios::RunDiagnoses diagnoses;
    if (panel) {
      diagnoses = score_and_print(spec, runs.back(), *panel);
      diagnoses.problems = panel->problems();
      for (const std::string& p : diagnoses.problems) std::cout << "problem       " << p << '\n';
    }
    if (!options.output_dir.empty() && spec.outputs.telemetry && !args.no_render) {
      const scenarios::RunRenderFiles files = scenarios::write_run_renders(
          options.output_dir, spec.world.robot, diagnoses, {args.video});
      if (!args.quiet) {
        std::cout << "renders       " << files.plots << " plot files in " << options.output_dir
                  << "/plots, " << files.frames << " frames in " << options.output_dir
                  << "/frames, report.md and report.html\n";
      }
    }
  }
  if (runs.size() > 1) print_table(runs);
  return 0;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run scenarios headless and write their telemetry (one CSV per topic) and run.json");
  cmd->add_option("scenarios", args->scenarios, "Scenario YAML files")
      ->required()
      ->transform(existing_data_file());
  cmd->add_option("-o,--out", args->out,
                  "Output directory (with several scenarios, one subdirectory each)");
  cmd->add_option("--seed", args->seed, "Override the scenarios' seed")->check(seed_number());
  cmd->add_option("--duration", args->duration, "Override the mission duration (s)")
      ->check(positive_seconds());
  cmd->add_flag("--no-telemetry", args->no_telemetry,
                "Write run.json only, no topic CSVs and no bag");
  cmd->add_flag("--no-bag", args->no_bag, "Write the topic CSVs without run.bag (a ROS 1 bag)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress line");
  CLI::Option* no_render =
      cmd->add_flag("--no-render", args->no_render,
                    "Write no plots, renders or report (by default the plots go to OUT/plots: "
                    "wheels, currents, ekf, scan, goal_status, trajectory, each .png and .svg; the "
                    "renders to OUT/frames: onset, first_diagnosis and end, each _top.png and "
                    "_chase.png; the report to OUT/report.md and OUT/report.html)");
  cmd->add_flag("--video", args->video,
                "Also render the run from above every 0.25 s into OUT/video: run.mp4 when "
                "ffmpeg is on the PATH, else the PNG frames")
      ->excludes(no_render);
  cmd->add_option(
      "--model", args->model,
      "Model directory (faultbench train): its diagnosers run live in the loop, "
      "their diagnoses on diagnostics (beside the robot's own) and printed as they change");
  add_external_diagnoser_options(*cmd, args->external);
  return {cmd, [args]() { return run(*args); }};
}

}  // namespace faultbench::app
