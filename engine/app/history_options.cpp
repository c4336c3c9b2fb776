#include "history_options.hpp"

#include <stdexcept>

#include "armtracker/history/history.hpp"
#include "cli_errors.hpp"

namespace armtracker::cli {

void addPatientOptions(CLI::App& command, PatientArgs& args) {
  command.add_option("--patient", args.id, "the patient's id (1 to 64 of A-Z a-z 0-9 . _ -)")->type_name("ID");
  command
      .add_option("--db", args.db,
                  "the patients' history database (default $XDG_DATA_HOME/armtracker/history.sqlite,\n"
                  "else ~/.local/share/armtracker/history.sqlite)")
      ->type_name("FILE");
}

std::optional<std::string> patient(const PatientArgs& args) {
  if (!args.id) {
    if (args.db) throw UsageError("--db goes with --patient");
    return std::nullopt;
  }
  try {
    history::validatePatientId(*args.id);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--patient: ") + e.what());
  }
  return args.id;
}

std::filesystem::path historyFile(const PatientArgs& args) {
  return args.db ? std::filesystem::path(*args.db) : history::defaultHistoryPath();
}

}  // namespace armtracker::cli
