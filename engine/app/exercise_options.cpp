#include "exercise_options.hpp"

#include <stdexcept>
#include <tuple>

#include "cli_errors.hpp"
#include "option_checks.hpp"

namespace armtracker::cli {
namespace {

int wholeNumber(const std::optional<double>& value, const char* option, double fallback, double lo, double hi) {
  const double v = value.value_or(fallback);
  if (!(v >= lo && v <= hi) || v != static_cast<double>(static_cast<long long>(v))) {
    throw UsageError(std::string(option) + ": expected a whole number in [" + std::to_string(static_cast<long long>(lo)) +
                     ", " + std::to_string(static_cast<long long>(hi)) + "]");
  }
  return static_cast<int>(v);
}

}  // namespace

void addExerciseOptions(CLI::App& command, ExerciseArgs& args) {
  addNumber(command, "--level", args.level, "1|2|3", "the exercise's level (default 1)");
  addNumber(command, "--seed", args.seed, "N", "the seed of the reach targets (default 1)");
  command.add_option("--movement", args.movement, "rom: the movement whose repetitions count (default shoulder_flexion)")
      ->type_name("shoulder_flexion|shoulder_abduction|elbow_flexion");
  command.add_option("--shape", args.shape, "path: the path traced (default circle)")->type_name("circle|figure_eight|line");
}

exercise::ExerciseConfig exerciseConfig(const ExerciseArgs& args, const std::string& name, const ArmGeometry& geometry) {
  exercise::ExerciseConfig config;
  config.kind = asUsage([&] { return exercise::parseExerciseKind(name); });
  config.level = wholeNumber(args.level, "--level", 1.0, 1.0, 3.0);
  config.seed = static_cast<unsigned>(wholeNumber(args.seed, "--seed", 1.0, 0.0, 2147483647.0));
  if (args.movement && config.kind != exercise::ExerciseKind::kRangeOfMotion) {
    throw UsageError("--movement goes with the rom exercise");
  }
  if (args.shape && config.kind != exercise::ExerciseKind::kPathFollowing) {
    throw UsageError("--shape goes with the path exercise");
  }
  config.movement = asUsage([&] { return exercise::parseRomMovement(args.movement.value_or("shoulder_flexion").c_str()); });
  config.shape = asUsage([&] { return exercise::parsePathShape(args.shape.value_or("circle").c_str()); });
  config.geometry = geometry;
  asUsage([&] {
    config.validate();
    return 0;
  });
  return config;
}

void addPatientNameOption(CLI::App& command, std::optional<std::string>& patient_name) {
  command.add_option("--patient-name", patient_name, "the patient's name, carried into the report as given")->type_name("NAME");
}

exercise_report::ReportInfo reportInfo(const std::optional<std::string>& patient_id,
                                       const std::optional<std::string>& patient_name, const std::string& source) {
  exercise_report::ReportInfo info;
  for (const auto& [option, given, field] : {std::tuple{"--patient", &patient_id, &info.patient_id},
                                             std::tuple{"--patient-name", &patient_name, &info.patient_name}}) {
    *field = given->value_or("");
    if (*given && field->find_first_not_of(" \t") == std::string::npos) {
      throw UsageError(std::string(option) + ": expected a non-blank value, got '" + *field + "'");
    }
  }
  info.date = exercise_report::localDateTimeNow();
  info.source = source;
  return info;
}

}  // namespace armtracker::cli
