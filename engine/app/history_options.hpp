#pragma once
// The history options that `exercise` and `history` share: --patient ID and --db FILE
// (default history::defaultHistoryPath()).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace armtracker::cli {

class Args;

extern const std::vector<std::string> kHistoryOptions;

// --patient, validated (UsageError naming the ID and what was expected); empty when absent,
// and then --db is refused, having nothing to record.
std::optional<std::string> patientFromArgs(const Args& args);
std::filesystem::path historyFileFromArgs(const Args& args);

}  // namespace armtracker::cli
