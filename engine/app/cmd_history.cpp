// armtracker history --patient ID: the patient's sessions from the history database
// (engine/history), one line each, and with --out DIR the progress page DIR/progress.html.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "armtracker/history/history.hpp"
#include "armtracker/history/progress_html.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "history_options.hpp"

namespace armtracker::cli {

namespace {

struct HistoryArgs {
  PatientArgs patient;
  std::optional<std::string> out;
};

int runHistory(const HistoryArgs& args) {
  if (!args.patient.id) throw UsageError("history needs --patient ID");
  const std::string patient_id = *patient(args.patient);
  history::HistoryDb db(historyFile(args.patient), history::Connection::Open::kExisting);
  std::vector<history::SessionRecord> sessions = db.lastSessions(patient_id);
  std::reverse(sessions.begin(), sessions.end());  // oldest first, as the trends read
  for (const history::SessionRecord& r : sessions) std::printf("%s\n", history::sessionLine(r).c_str());
  std::fprintf(stderr, "patient %s: %zu sessions in %s\n", patient_id.c_str(), sessions.size(), db.file().c_str());
  if (const auto& out = args.out) {
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (ec) throw history::HistoryError(*out + ": cannot create the directory (" + ec.message() + "), expected a writable directory for progress.html");
    const std::filesystem::path page = std::filesystem::path(*out) / "progress.html";
    history::writeProgressHtml(page, patient_id, sessions);
    std::fprintf(stderr, "-> %s\n", page.c_str());
  }
  return 0;
}

}  // namespace

void addHistory(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<HistoryArgs>();
  CLI::App* command = app.add_subcommand("history", "a patient's recorded exercise sessions, and their trends as an HTML page");
  command->footer(
      "Prints one line per session that `armtracker exercise --patient ID` recorded, oldest first: time\n"
      "(UTC), exercise, level, duration, score, the shoulder flexion, abduction and elbow flexion\n"
      "maxima, and the reach times, repetitions or path deviation. --db as for exercise (the file must\n"
      "exist); a database of schema version 1 is migrated, one newer than this armtracker knows is\n"
      "refused (exit 2).");
  addPatientOptions(*command, args->patient);
  command
      ->add_option("--out", args->out,
                   "write DIR/progress.html, a self-contained page with line charts of the range-of-motion\n"
                   "maxima, reach times and scores across the sessions")
      ->type_name("DIR");
  commands.push_back({command, [args] { return runHistory(*args); }});
}

}  // namespace armtracker::cli
