// armtracker bench, the benchmarks' group, and bench broad DIR: accuracy on the BROAD benchmark's trials, per
// filter (bench arm: cmd_bench_arm.cpp).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "armtracker/eval/orientation_metrics.hpp"
#include "armtracker/io/imu_csv.hpp"
#include "cli_errors.hpp"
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

struct BroadArgs {
  std::string dir;
  FilterArgs filter;
};

int benchBroad(const BroadArgs& args) {
  const std::filesystem::path dir = args.dir;
  const FilterConfig config = filterConfig(args.filter);
  const std::vector<std::string> names = args.filter.names.empty() ? filterNames() : args.filter.names;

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

void addBench(CLI::App& app, Commands& commands) {
  CLI::App* bench = app.add_subcommand("bench", "accuracy and speed benchmarks: bench broad DIR, bench arm");
  bench->require_subcommand(1);
  auto args = std::make_shared<BroadArgs>();
  CLI::App* broad = bench->add_subcommand("broad", "the filters over the BROAD benchmark's trials (Laidig et al. 2021)");
  broad->footer(
      "Runs each filter over every trial CSV in DIR and prints per-trial and mean total / heading /\n"
      "inclination RMSE in degrees over the movement phases, and the time per sample.");
  broad->add_option("dir", args->dir, "the directory of the trial CSVs")->type_name("DIR")->required();
  addFilterOptions(*broad, args->filter, FilterCount::kEach, filterNames());
  commands.push_back({broad, [args] { return benchBroad(*args); }});
  addBenchArm(*bench, commands);
}

}  // namespace armtracker::cli
