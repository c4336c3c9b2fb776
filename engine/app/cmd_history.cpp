// armtracker history --patient ID: the patient's sessions from the history database
// (engine/history), one line each, and with --out DIR the progress page DIR/progress.html.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "armtracker/history/history.hpp"
#include "armtracker/history/progress_html.hpp"
#include "cli_args.hpp"
#include "commands.hpp"
#include "history_options.hpp"

namespace armtracker::cli {

int runHistory(const std::vector<std::string>& words) {
  std::vector<std::string> options = kHistoryOptions;
  options.push_back("--out");
  const Args args(words, options, {});
  if (args.helpRequested()) {
    printUsage("history", SharedOptions::kNone);
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("history takes no positional argument, got '" + args.positional()[0] + "'");
  if (!args.has("--patient")) throw UsageError("history needs --patient ID");
  const std::string patient = *patientFromArgs(args);
  history::HistoryDb db(historyFileFromArgs(args), history::Connection::Open::kExisting);
  std::vector<history::SessionRecord> sessions = db.lastSessions(patient);
  std::reverse(sessions.begin(), sessions.end());  // oldest first, as the trends read
  for (const history::SessionRecord& r : sessions) std::printf("%s\n", history::sessionLine(r).c_str());
  std::fprintf(stderr, "patient %s: %zu sessions in %s\n", patient.c_str(), sessions.size(), db.file().c_str());
  if (const auto out = args.value("--out")) {
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (ec) throw history::HistoryError(*out + ": cannot create the directory (" + ec.message() + "), expected a writable directory for progress.html");
    const std::filesystem::path page = std::filesystem::path(*out) / "progress.html";
    history::writeProgressHtml(page, patient, sessions);
    std::fprintf(stderr, "-> %s\n", page.c_str());
  }
  return 0;
}

}  // namespace armtracker::cli
