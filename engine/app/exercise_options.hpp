#pragma once
// The exercise options that `exercise`, `simulate --exercise` and `view --exercise` share:
// --level, --seed, --movement (rom), --shape (path); and the report's --patient-name NAME.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "armtracker/exercise/session.hpp"
#include "armtracker/exercise_report/report.hpp"

namespace armtracker::cli {

struct ExerciseArgs {
  std::optional<double> level;
  std::optional<double> seed;  // also the simulator's seed in simulate and view
  std::optional<std::string> movement;
  std::optional<std::string> shape;
};

void addExerciseOptions(CLI::App& command, ExerciseArgs& args);

// The exercise NAME (reach, rom, path) with the options; validated. Throws UsageError naming
// the option and what was expected.
exercise::ExerciseConfig exerciseConfig(const ExerciseArgs& args, const std::string& name, const ArmGeometry& geometry);

// --patient-name NAME, carried into the report.
void addPatientNameOption(CLI::App& command, std::optional<std::string>& patient_name);

// The report's patient (--patient, --patient-name; each optional, neither may be blank), the
// local time now as its date, and `source` (the recording, or "live session"). Throws
// UsageError naming the option.
exercise_report::ReportInfo reportInfo(const std::optional<std::string>& patient_id,
                                       const std::optional<std::string>& patient_name, const std::string& source);

}  // namespace armtracker::cli
