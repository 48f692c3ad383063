#pragma once
// The evaluation half of a campaign: one simulation per held-out run with every diagnoser
// observing it — the first in the loop as the run's supervisor (its actions reach the robot),
// the others watching the same messages — and each diagnoser scored against the run's ground
// truth.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/diagnoser.h"
#include "diagnosis/scoring.h"
#include "diagnosis/telemetry_run.h"
#include "scenarios/campaign.h"
#include "scenarios/runner.h"
#include "scenarios/supervisor.h"

namespace faultbench::scenarios {

// Feeds every message to each diagnoser and keeps their events. The first diagnoser's
// DiagnosticArrays are published on `diagnostics` (beside the robot's own), and its action goes
// to the robot whenever it changes from the last one given (the mission starts on `continue`).
// Diagnoser arrays it meets on the topic, its own live or a recorded run's, go to no diagnoser.
class DiagnoserPanel : public Supervisor {
 public:
  explicit DiagnoserPanel(std::vector<std::unique_ptr<diagnosis::Diagnoser>> diagnosers,
                          bool in_the_loop = true);
  ~DiagnoserPanel() override;

  void on_message(const robots::TopicMessage& msg) override;
  std::vector<robots::TopicMessage> take_outputs() override;
  std::optional<diagnosis::Action> take_action() override;

  // Closes every diagnoser's ticks up to end_ns (the end of the run).
  void finish(std::int64_t end_ns);

  std::size_t size() const { return diagnosers_.size(); }
  // Whether the first diagnoser's actions reach the robot.
  bool in_the_loop() const { return in_the_loop_; }
  diagnosis::Diagnoser& diagnoser(std::size_t i) { return *diagnosers_[i]; }
  const std::vector<diagnosis::DiagnosisEvent>& events(std::size_t i) const { return events_[i]; }
  // What went wrong with its diagnosers from outside the bench (diagnosis::ExternalDiagnoser:
  // crashed, hung, bad answers), one sentence each.
  std::vector<std::string> problems() const;
  // Called with each event of the first diagnoser whose class, component or action differs from
  // the one before (for printing diagnoses as they change).
  void on_change(std::function<void(const diagnosis::DiagnosisEvent&)> callback) {
    on_change_ = std::move(callback);
  }

 private:
  void take(std::size_t i, std::vector<diagnosis::DiagnosisEvent> events);

  std::vector<std::unique_ptr<diagnosis::Diagnoser>> diagnosers_;
  std::vector<std::vector<diagnosis::DiagnosisEvent>> events_;
  bool in_the_loop_;
  diagnosis::Action last_action_ = diagnosis::Action::kContinue;
  std::optional<diagnosis::Action> pending_action_;
  std::function<void(const diagnosis::DiagnosisEvent&)> on_change_;
};

// The scorer's ground truth of a finished run: the case, and every fault that acted, its class
// and components from the scenario (scenarios/fault_truth.h), its onset and end from the
// summary; the run from 0 to the mission's duration.
diagnosis::GroundTruth run_ground_truth(const ScenarioSpec& spec, const RunSummary& summary);

// What the in-the-loop diagnoser's actions (summary.actions, from `events`) did, judged on the
// ground truth as diagnosis::ActionOutcome defines, and where the mission ended.
diagnosis::ClosedLoop closed_loop(const diagnosis::GroundTruth& truth, const RunSummary& summary,
                                  const std::vector<diagnosis::DiagnosisEvent>& events);

struct EvaluatedRun {
  CampaignRun run;
  diagnosis::GroundTruth truth;
  RunSummary summary;
  std::vector<std::vector<diagnosis::DiagnosisEvent>> events;  // per diagnoser, panel order
  std::vector<diagnosis::RunScore> scores;                     // per diagnoser, panel order
  std::vector<std::string> problems;                           // DiagnoserPanel::problems()
};

// Runs spec once with the panel in the loop (or watching only, when it is not) and scores each
// diagnoser with rule. output_dir and provenance as RunOptions has them.
EvaluatedRun evaluate_run(const ScenarioSpec& spec, const CampaignRun& run, DiagnoserPanel& panel,
                          const diagnosis::PersistenceRule& rule,
                          const std::string& output_dir = "", const RunProvenance& provenance = {});

// A recorded message stamped more than this after every message before it is taken for a corrupt
// stamp (or a second log joined on), not a gap to tick the diagnosers through: ticking every
// 0.1 s up to a stamp a century ahead would never end. One hour.
inline constexpr std::int64_t kMaxClockJumpNs = 3'600'000'000'000;

// Replays a recorded run (a CSV directory or a bag) through the panel (every recorded topic but
// the ground truth, in the reader's order) and closes the ticks at run.json's duration
// (diagnosis::ground_truth_directory), or at the last message when there is no run.json. The
// same calls as a live run: a recording gives the live run's events. Returns the stamps of the
// messages the panel was given, and how many it was not (kMaxClockJumpNs).
diagnosis::ReplayedSpan diagnose_recorded_run(const std::string& recording, DiagnoserPanel& panel,
                                              const robots::TopicRemap& remap = {});

}  // namespace faultbench::scenarios
