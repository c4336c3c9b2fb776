#pragma once
// The exercise options that `exercise` and `view --exercise` share: --level, --seed,
// --movement (rom), --shape (path), and the report's --patient ID and --patient-name NAME.
#include <string>
#include <vector>

#include "armtracker/exercise/session.hpp"
#include "armtracker/exercise_report/report.hpp"

namespace armtracker::cli {

class Args;

extern const std::vector<std::string> kExerciseOptions;

// The exercise NAME (reach, rom, path) with the options; validated. Throws UsageError naming
// the option and what was expected.
exercise::ExerciseConfig exerciseConfigFromArgs(const Args& args, const std::string& name, const ArmGeometry& geometry);

// The report's patient (--patient, --patient-name; each optional, neither may be blank), the
// local time now as its date, and `source` (the recording, or "live session"). Throws
// UsageError naming the option.
exercise_report::ReportInfo reportInfoFromArgs(const Args& args, const std::string& source);

}  // namespace armtracker::cli
