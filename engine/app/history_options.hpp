#pragma once
// The history options that `exercise`, `history` and `view` share: --patient ID and --db FILE
// (default history::defaultHistoryPath()).
#include <filesystem>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace armtracker::cli {

struct PatientArgs {
  std::optional<std::string> id;
  std::optional<std::string> db;
};

void addPatientOptions(CLI::App& command, PatientArgs& args);

// --patient, validated (UsageError naming the ID and what was expected); empty when absent,
// and then --db is refused, having nothing to record.
std::optional<std::string> patient(const PatientArgs& args);
std::filesystem::path historyFile(const PatientArgs& args);

}  // namespace armtracker::cli
