// armtracker bench broad DIR: accuracy on the BROAD benchmark's trials, per filter.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "armtracker/eval/orientation_metrics.hpp"
#include "armtracker/io/imu_csv.hpp"
#include "commands.hpp"
#include "filter_options.hpp"
#include "run_filter.hpp"

namespace armtracker::cli {

namespace {

struct Trial {
  std::string name;
  io::ImuRecording recording;
};

std::vector<Trial> loadTrials(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw UsageError(dir.string() + ": not a directory");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".csv") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UsageError(dir.string() + ": no trial .csv files");
  std::vector<Trial> trials;
  for (const auto& file : files) {
    Trial trial{file.stem().string(), io::readImuCsv(file)};
    if (trial.recording.truth_q_world_from_sensor.empty()) {
      throw UsageError(file.string() + ": no truth columns q_w,q_x,q_y,q_z");
    }
    trials.push_back(std::move(trial));
  }
  return trials;
}

int benchBroad(const Args& args) {
  if (args.positional().size() != 2) throw UsageError("bench broad needs the directory of the trials");
  const std::filesystem::path dir = args.positional()[1];
  const FilterConfig config = filterConfigFromArgs(args);
  std::vector<std::string> names = args.values("--filter");
  if (names.empty()) names = filterNames();
  for (const auto& n : names) makeFilter(n, config);  // unknown names fail before the long part

  const std::vector<Trial> trials = loadTrials(dir);
  std::printf("BROAD benchmark (Laidig, Caruso, Cereatti, Seel 2021, CC BY 4.0): %zu trials in %s\n", trials.size(),
              dir.string().c_str());
  std::printf("RMSE in degrees over the movement phases, total / heading / inclination\n\n");
  std::printf("%-46s", "trial");
  for (const auto& n : names) std::printf("  %-22s", n.c_str());
  std::printf("\n");

  const std::size_t filters = names.size();
  std::vector<eval::OrientationErrorDeg> sums(filters);
  std::vector<double> seconds(filters, 0.0);
  std::size_t total_samples = 0;
  for (const Trial& trial : trials) {
    std::printf("%-46s", trial.name.c_str());
    for (std::size_t f = 0; f < filters; ++f) {
      auto filter = makeFilter(names[f], config);
      const FilterRun run = runFilter(*filter, trial.recording);
      const eval::OrientationRmse rmse = eval::orientationRmse(
          run.q_world_from_sensor, trial.recording.truth_q_world_from_sensor, trial.recording.movement);
      const auto& e = rmse.rmse_deg;
      std::printf("  %6.2f /%6.2f /%6.2f  ", e.total, e.heading, e.inclination);
      sums[f].total += e.total;
      sums[f].heading += e.heading;
      sums[f].inclination += e.inclination;
      seconds[f] += run.seconds;
    }
    total_samples += trial.recording.samples.size();
    std::printf("\n");
    std::fflush(stdout);
  }
  const double n = static_cast<double>(trials.size());
  std::printf("%-46s", "mean");
  for (std::size_t f = 0; f < filters; ++f) {
    std::printf("  %6.2f /%6.2f /%6.2f  ", sums[f].total / n, sums[f].heading / n, sums[f].inclination / n);
  }
  std::printf("\n%-46s", "time per sample (ns, whole update incl. checks)");
  for (std::size_t f = 0; f < filters; ++f) {
    std::printf("  %-22.0f", seconds[f] / static_cast<double>(total_samples) * 1e9);
  }
  std::printf("\n");
  return 0;
}

}  // namespace

int runBench(const std::vector<std::string>& words) {
  const Args args(words, {"--filter", "--params", "--upper-arm", "--forearm", "--side", "--init", "--lever-arm", "--seeds",
                                  "--suite"},
                  {});
  if (args.helpRequested()) {
    printUsage("bench", SharedOptions::kFilter);
    return 0;
  }
  if (args.positional().empty()) throw UsageError("which benchmark? expected 'broad DIR' or 'arm'");
  if (args.positional()[0] == "broad") {
    for (const char* option : {"--seeds", "--suite"}) {
      if (args.has(option)) throw UsageError(std::string(option) + " goes with bench arm");
    }
    return benchBroad(args);
  }
  if (args.positional()[0] == "arm") {
    if (args.positional().size() != 1) throw UsageError("bench arm takes no directory");
    return runBenchArm(args);
  }
  throw UsageError("unknown benchmark '" + args.positional()[0] + "', expected 'broad' or 'arm'");
}

}  // namespace armtracker::cli
