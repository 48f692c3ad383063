#pragma once
// `faultbench diagnose CSVDIR --model MODELDIR [--json]`: a recorded run replayed through the
// diagnosers of a model, its diagnoses printed as they change, and scored against run.json's
// ground truth when the directory has one.

#include <string>

#include "app/command.h"
#include "diagnosis/diagnosis_event.h"

namespace faultbench::app {

Command add_diagnose_command(CLI::App& app);

// One line: "12.300 s  two_tier  AbNormalFlatyre  front_right_wheel  slow_down  0.92".
std::string diagnosis_line(const diagnosis::DiagnosisEvent& e);

}  // namespace faultbench::app
