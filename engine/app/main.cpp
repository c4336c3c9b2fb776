// armtracker: one executable with subcommands. `armtracker --help` lists them and `armtracker
// COMMAND --help` gives a command's options: CLI11 makes both from the options each command
// declares (commands.hpp), so the help cannot drift from what is parsed.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "armtracker/assets/asset_error.hpp"
#include "armtracker/exercise_report/report.hpp"
#include "armtracker/history/sqlite.hpp"
#include "armtracker/io/csv_table.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"

namespace armtracker::cli {
namespace {

// The deepest subcommand the words chose so far (the app itself before any).
const CLI::App& chosenCommand(const CLI::App& app) {
  const CLI::App* command = &app;
  while (!command->get_subcommands().empty()) command = command->get_subcommands().front();
  return *command;
}

// "armtracker bench arm".
std::string commandPath(const CLI::App& command) {
  const CLI::App* parent = command.get_parent();
  return parent == nullptr ? command.get_name() : commandPath(*parent) + " " + command.get_name();
}

// The one error path: the current exception (CLI11's parse errors, a command's UsageError,
// bad input, anything else) as "armtracker COMMAND: message" on stderr and an exit status.
int reportError(const CLI::App& app, int argc, char** argv) {
  const CLI::App& command = chosenCommand(app);
  const std::string name = commandPath(command);
  const auto usage = [&](const std::string& message) {
    if (&command == &app) {
      // No command chosen: a word that is none, or none at all; the overview lists them.
      const bool unknown = argc > 1 && argv[1][0] != '-';
      std::fprintf(stderr, "%s: %s\n\n%s", name.c_str(),
                   unknown ? ("unknown command '" + std::string(argv[1]) + "'").c_str() : message.c_str(),
                   app.help().c_str());
    } else {
      std::fprintf(stderr, "%s: %s\n('%s --help' lists its options)\n", name.c_str(), message.c_str(), name.c_str());
    }
    return 2;
  };
  const auto failed = [&](const std::exception& e, int status) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return status;
  };
  try {
    throw;
  } catch (const CLI::Success&) {  // --help: the chosen command's help (CLI11 follows the choice) on stdout
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    return usage(e.what());
  } catch (const UsageError& e) {
    return usage(e.what());
  } catch (const InputError& e) {  // a recording that cannot be tracked as it is
    return failed(e, 2);
  } catch (const io::CsvError& e) {
    return failed(e, 2);
  } catch (const assets::AssetError& e) {  // a model file that cannot be used
    return failed(e, 2);
  } catch (const history::HistoryError& e) {  // a history database that cannot be used
    return failed(e, 2);
  } catch (const exercise_report::ReportError& e) {  // a report that cannot be written
    return failed(e, 2);
  } catch (const std::exception& e) {
    return failed(e, 1);
  }
}

}  // namespace
}  // namespace armtracker::cli

int main(int argc, char** argv) {
  using namespace armtracker::cli;
  CLI::App app("armtracker - a 4-DOF wearable arm motion tracker (one IMU on the upper arm, a potentiometer on the elbow)",
               "armtracker");
  app.require_subcommand(1);
  app.get_formatter()->column_width(30);
  app.footer(
      "'armtracker COMMAND --help' lists a command's options. Exit status: 0 success, 1 a runtime\n"
      "failure, 2 bad input (usage, or a file that cannot be used: its message names the file,\n"
      "line or field and what was expected).");
  Commands commands;
  for (const auto add : {addEstimate, addBench, addSimulate, addTrack, addTune, addView, addScreenshot, addMakeModel,
                         addVirtualDevice, addExport, addExercise, addHistory}) {
    add(app, commands);
  }
  try {
    app.parse(argc, argv);
    for (const Command& command : commands) {
      if (command.app->parsed()) return command.run();
    }
    return 2;  // not reached: CLI11 refuses a command line that chooses no command
  } catch (...) {
    return reportError(app, argc, argv);
  }
}
