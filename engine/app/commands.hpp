#pragma once
// The subcommands of `armtracker`. Each registers itself on the CLI11 app with its options, so
// that its --help is made from them, and adds what runs it once they are parsed. A run returns
// the exit status (0 success, 1 a runtime failure) or throws; main() reports every error in one
// place (docs/conventions.md, "Errors"): 2 for usage and bad input, 1 for anything else.
#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

namespace armtracker::cli {

struct Command {
  const CLI::App* app;  // the subcommand: parsed() when the command line chose it
  std::function<int()> run;
};
using Commands = std::vector<Command>;

void addView(CLI::App& app, Commands& commands);
void addScreenshot(CLI::App& app, Commands& commands);
void addTrack(CLI::App& app, Commands& commands);  // and evaluate
void addTune(CLI::App& app, Commands& commands);
void addVirtualDevice(CLI::App& app, Commands& commands);
void addSimulate(CLI::App& app, Commands& commands);
void addBench(CLI::App& app, Commands& commands);  // bench broad; bench arm through addBenchArm
void addBenchArm(CLI::App& bench, Commands& commands);
void addEstimate(CLI::App& app, Commands& commands);
void addExport(CLI::App& app, Commands& commands);
void addExercise(CLI::App& app, Commands& commands);
void addHistory(CLI::App& app, Commands& commands);
void addMakeModel(CLI::App& app, Commands& commands);

}  // namespace armtracker::cli
