#include "exercise_options.hpp"

#include <stdexcept>
#include <utility>

#include "cli_args.hpp"

namespace armtracker::cli {
namespace {

int wholeNumber(const Args& args, const char* option, double fallback, double lo, double hi) {
  const double v = args.number(option, fallback);
  if (!(v >= lo && v <= hi) || v != static_cast<double>(static_cast<long long>(v))) {
    throw UsageError(std::string(option) + ": expected a whole number in [" + std::to_string(static_cast<long long>(lo)) +
                     ", " + std::to_string(static_cast<long long>(hi)) + "]");
  }
  return static_cast<int>(v);
}

}  // namespace

const std::vector<std::string> kExerciseOptions = {"--level", "--seed", "--movement", "--shape", "--patient",
                                                   "--patient-name"};

exercise::ExerciseConfig exerciseConfigFromArgs(const Args& args, const std::string& name, const ArmGeometry& geometry) {
  exercise::ExerciseConfig config;
  config.kind = asUsage([&] { return exercise::parseExerciseKind(name); });
  config.level = wholeNumber(args, "--level", 1.0, 1.0, 3.0);
  config.seed = static_cast<unsigned>(wholeNumber(args, "--seed", 1.0, 0.0, 2147483647.0));
  if (args.has("--movement") && config.kind != exercise::ExerciseKind::kRangeOfMotion) {
    throw UsageError("--movement goes with the rom exercise");
  }
  if (args.has("--shape") && config.kind != exercise::ExerciseKind::kPathFollowing) {
    throw UsageError("--shape goes with the path exercise");
  }
  config.movement = asUsage(
      [&] { return exercise::parseRomMovement(args.value("--movement").value_or("shoulder_flexion").c_str()); });
  config.shape = asUsage([&] { return exercise::parsePathShape(args.value("--shape").value_or("circle").c_str()); });
  config.geometry = geometry;
  asUsage([&] { config.validate(); return 0; });
  return config;
}

exercise_report::ReportInfo reportInfoFromArgs(const Args& args, const std::string& source) {
  exercise_report::ReportInfo info;
  for (const auto& [option, field] : {std::pair{"--patient", &info.patient_id}, std::pair{"--patient-name", &info.patient_name}}) {
    *field = args.value(option).value_or("");
    if (args.has(option) && field->find_first_not_of(" \t") == std::string::npos) {
      throw UsageError(std::string(option) + ": expected a non-blank value, got '" + *field + "'");
    }
  }
  info.date = exercise_report::localDateTimeNow();
  info.source = source;
  return info;
}

}  // namespace armtracker::cli
