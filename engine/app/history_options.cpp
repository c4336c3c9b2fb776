#include "history_options.hpp"

#include <stdexcept>

#include "armtracker/history/history.hpp"
#include "cli_args.hpp"

namespace armtracker::cli {

const std::vector<std::string> kHistoryOptions = {"--patient", "--db"};

std::optional<std::string> patientFromArgs(const Args& args) {
  const std::optional<std::string> patient = args.value("--patient");
  if (!patient) {
    if (args.has("--db")) throw UsageError("--db goes with --patient");
    return std::nullopt;
  }
  try {
    history::validatePatientId(*patient);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--patient: ") + e.what());
  }
  return patient;
}

std::filesystem::path historyFileFromArgs(const Args& args) {
  const std::optional<std::string> db = args.value("--db");
  return db ? std::filesystem::path(*db) : history::defaultHistoryPath();
}

}  // namespace armtracker::cli
