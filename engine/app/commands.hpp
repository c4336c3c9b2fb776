#pragma once
// The subcommands of `armtracker`. Each takes the words after its name and returns the
// process exit status: 0 success, 1 a runtime failure, 2 bad input (usage, or a file that
// cannot be used). Each prints its own usage for --help.
#include <string>
#include <vector>

namespace armtracker::cli {

struct Command {
  const char* name;
  const char* summary;
  const char* usage;  // full --help text
  int (*run)(const std::vector<std::string>& words);
};

const std::vector<Command>& commands();
// The --help text of a subcommand, with the filter options that several share appended.
// Which shared options a command's help lists after its usage.
enum class SharedOptions { kNone, kFilter, kTracking };
void printUsage(const char* name, SharedOptions shared);

int runEstimate(const std::vector<std::string>& words);
int runBench(const std::vector<std::string>& words);
int runSimulate(const std::vector<std::string>& words);
int runTrack(const std::vector<std::string>& words);
int runEvaluate(const std::vector<std::string>& words);
int runView(const std::vector<std::string>& words);
int runScreenshot(const std::vector<std::string>& words);
int runMakeModel(const std::vector<std::string>& words);
int runVirtualDevice(const std::vector<std::string>& words);
int runExport(const std::vector<std::string>& words);
int runExercise(const std::vector<std::string>& words);
int runHistory(const std::vector<std::string>& words);

class Args;
int runBenchArm(const Args& args);

}  // namespace armtracker::cli
