// armtracker bench arm: the simulated suites (sim/bench_suites.hpp) tracked by each filter.
// The suites are defined in the tracker; this file only runs them and prints.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/eval/consistency.hpp"
#include "armtracker/eval/disturbed_trial.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/sim/bench_suites.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/arm_errors.hpp"
#include "arm_error_table.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "progress.hpp"
#include "tracking_options.hpp"

namespace armtracker::cli {

namespace {

struct ErrorSum {
  ArmErrors sum{};
  eval::ConsistencyMean consistency;
  int trials = 0;
  void add(const ArmErrors& e, const eval::AttitudeConsistency& c) {
    consistency.add(c);
    sum.elbow_rmse_m += e.elbow_rmse_m;
    sum.wrist_rmse_m += e.wrist_rmse_m;
    sum.orientation_rmse_deg += e.orientation_rmse_deg;
    sum.elbow_angle_rmse_deg += e.elbow_angle_rmse_deg;
    ++trials;
  }
  ArmErrors mean() const {
    ArmErrors m = sum;
    const double n = trials;
    m.elbow_rmse_m /= n;
    m.wrist_rmse_m /= n;
    m.orientation_rmse_deg /= n;
    m.elbow_angle_rmse_deg /= n;
    return m;
  }
};

ArmRecording trialRecording(const sim::BenchTrial& trial, const ArmGeometry& geometry) {
  return sim::toRecording(sim::simulateTrial(trial, geometry));
}

// The clean and hard-iron suites: mean of per-trial RMSE per motion, per speed and overall.
// `progress` counts the trials from `trials_before` (the filters run before this one).
void printRmseSuite(const std::vector<sim::BenchTrial>& trials, const ArmTrackingParams& params, Progress& progress,
                    std::size_t trials_before) {
  std::map<std::string, ErrorSum> by_motion, by_speed;
  ErrorSum all;
  struct TrialRow {
    sim::BenchTrial trial;
    ArmErrors errors;
    eval::AttitudeConsistency consistency;
  };
  std::vector<TrialRow> per_trial;
  for (const sim::BenchTrial& trial : trials) {
    progress.update(++trials_before);
    const ArmRecording recording = trialRecording(trial, params.geometry);
    const ArmTrack track = trackRecording(recording, params);
    const ArmErrors e = armErrors(track, recording);
    const eval::AttitudeConsistency c = eval::attitudeConsistency(track, recording);
    by_motion[std::string(sim::motionName(trial.motion.motion))].add(e, c);
    by_speed[std::string(sim::speedName(trial.motion.speed))].add(e, c);
    all.add(e, c);
    per_trial.push_back({trial, e, c});
  }
  progress.clear();  // the table goes where the progress line was
  std::printf("\nfilter '%s': per trial\n", params.filter_name.c_str());
  printArmErrorHeader("");
  for (const TrialRow& row : per_trial) {
    const std::string label = std::string(sim::motionName(row.trial.motion.motion)) + " " +
                              std::string(sim::speedName(row.trial.motion.speed)) + " seed " +
                              std::to_string(row.trial.motion.seed);
    printArmErrors(label.c_str(), row.errors, row.consistency);
  }
  std::printf("\nfilter '%s': mean of per-trial RMSE, NEES and heading within 2 sigma\n", params.filter_name.c_str());
  printArmErrorHeader("");
  for (const auto& [label, sum] : by_motion) printArmErrors(label.c_str(), sum.mean(), sum.consistency.mean());
  for (const auto speed : sim::kAllSpeeds) {
    const ErrorSum& sum = by_speed[std::string(sim::speedName(speed))];
    const std::string label = "speed " + std::string(sim::speedName(speed));
    printArmErrors(label.c_str(), sum.mean(), sum.consistency.mean());
  }
  printArmErrors("all trials", all.mean(), all.consistency.mean());
}

std::string degrees(const std::optional<double>& value) {
  char text[16];
  if (!value) return "-";
  std::snprintf(text, sizeof text, "%.2f", *value);
  return text;
}

// The consistency columns (eval/consistency.hpp): "-" for a filter that keeps no covariance.
std::string neesText(const eval::AttitudeConsistency& c) {
  char text[16];
  if (c.samples == 0) return "-";
  std::snprintf(text, sizeof text, "%.2f", c.nees_mean);
  return text;
}

std::string withinText(const eval::AttitudeConsistency& c) {
  char text[16];
  if (c.samples == 0) return "-";
  std::snprintf(text, sizeof text, "%.1f", c.heading_within_2sigma * 100.0);
  return text;
}

const std::vector<std::string> kDefaultFilters = {"robust", "paper"};

const char* const kDisturbedRow = "%-26s %-6s %4s %6s %5s %6s %5s %5s %5s %6s %6s %6s %6s %6s %6s %6s %7s %6s %7s\n";

// The disturbed suite: per trial the disturbance, the arm's RMSE and the heading deflection
// against the undisturbed twin (eval/disturbed_trial.hpp), then the means and the worst residuals.
void printDisturbedSuite(const std::vector<sim::BenchTrial>& trials, const ArmTrackingParams& params, Progress& progress,
                         std::size_t trials_before) {
  progress.clear();  // each row goes where the progress line was
  std::printf("\nfilter '%s': heading deflection (deg), the run against the same trial without its disturbance;\n"
              "wander: that twin's own heading change against the truth from before the onset to +5 s\n",
              params.filter_name.c_str());
  std::printf(kDisturbedRow, "motion", "speed", "seed", "uT", "at s", "for s", "ramp", "sway", "iron", "elbow", "wrist",
              "peak", "+1 s", "+2 s", "+5 s", "final", "wander", "NEES", "hdg 2sd");
  std::printf(kDisturbedRow, "", "", "", "", "", "", "s", "deg", "uT", "cm", "cm", "", "", "", "", "", "", "3 dof", "%");
  ErrorSum errors;
  double peak_sum_deg = 0.0;
  double left_sum_deg[3] = {0.0, 0.0, 0.0};
  int temporary = 0;
  std::pair<double, std::string> worst_left_5s{-1.0, ""}, worst_final_stays{-1.0, ""};
  for (const sim::BenchTrial& trial : trials) {
    progress.update(++trials_before);
    const eval::DisturbedTrialResult result = eval::evaluateDisturbedTrial(trial, params);
    const ArmErrors& e = result.errors;
    const eval::HeadingDeflection& deflection = result.deflection;
    const sim::MagDisturbance& d = trial.sensors.mag_disturbances.front();
    const std::string motion(sim::motionName(trial.motion.motion));
    const std::string label = motion + " seed " + std::to_string(trial.motion.seed);
    const double sway_deg = *std::max_element(trial.trunk_sway.amplitude_rad.begin(), trial.trunk_sway.amplitude_rad.end()) *
                            kDegPerRad;
    progress.clear();
    char numbers[12][16];
    std::snprintf(numbers[0], 16, "%.0f", d.field_G_ut.norm());
    std::snprintf(numbers[1], 16, "%.1f", d.start_s);
    std::snprintf(numbers[2], 16, "%.1f", d.duration_s);
    std::snprintf(numbers[3], 16, "%.1f", d.ramp_s);
    std::snprintf(numbers[4], 16, "%.0f", sway_deg);
    std::snprintf(numbers[5], 16, "%.0f", trial.sensors.mag_hard_iron_ut);
    std::snprintf(numbers[6], 16, "%.2f", e.elbow_rmse_m * 100.0);
    std::snprintf(numbers[7], 16, "%.2f", e.wrist_rmse_m * 100.0);
    std::printf(kDisturbedRow, motion.c_str(), std::string(sim::speedName(trial.motion.speed)).c_str(),
                std::to_string(trial.motion.seed).c_str(), numbers[0], numbers[1], d.stays() ? "stays" : numbers[2],
                numbers[3], numbers[4], numbers[5], numbers[6], numbers[7], degrees(deflection.peak_deg).c_str(),
                degrees(deflection.left_1s_deg).c_str(), degrees(deflection.left_2s_deg).c_str(),
                degrees(deflection.left_5s_deg).c_str(), degrees(deflection.final_deg).c_str(),
                degrees(result.twin_wander.left_5s_deg).c_str(), neesText(result.consistency).c_str(),
                withinText(result.consistency).c_str());
    errors.add(e, result.consistency);
    peak_sum_deg += deflection.peak_deg;
    if (d.stays()) {
      worst_final_stays = std::max(worst_final_stays, {deflection.final_deg, label});
    } else if (deflection.left_1s_deg && deflection.left_2s_deg && deflection.left_5s_deg) {
      left_sum_deg[0] += *deflection.left_1s_deg;
      left_sum_deg[1] += *deflection.left_2s_deg;
      left_sum_deg[2] += *deflection.left_5s_deg;
      ++temporary;
      worst_left_5s = std::max(worst_left_5s, {*deflection.left_5s_deg, label});
    }
  }
  progress.clear();
  const ArmErrors mean = errors.mean();
  const auto meanOf = [](double sum, int n) { return n > 0 ? std::optional<double>(sum / n) : std::nullopt; };
  char elbow[16], wrist[16];
  std::snprintf(elbow, sizeof elbow, "%.2f", mean.elbow_rmse_m * 100.0);
  std::snprintf(wrist, sizeof wrist, "%.2f", mean.wrist_rmse_m * 100.0);
  std::printf(kDisturbedRow, "mean", "", "", "", "", "", "", "", "", elbow, wrist,
              degrees(meanOf(peak_sum_deg, errors.trials)).c_str(), degrees(meanOf(left_sum_deg[0], temporary)).c_str(),
              degrees(meanOf(left_sum_deg[1], temporary)).c_str(), degrees(meanOf(left_sum_deg[2], temporary)).c_str(), "", "",
              neesText(errors.consistency.mean()).c_str(), withinText(errors.consistency.mean()).c_str());
  if (worst_left_5s.first >= 0.0) {
    std::printf("worst +5 s: %.2f deg (%s)\n", worst_left_5s.first, worst_left_5s.second.c_str());
  }
  if (worst_final_stays.first >= 0.0) {
    std::printf("worst final of those that stay: %.2f deg (%s)\n", worst_final_stays.first,
                worst_final_stays.second.c_str());
  }
}

struct BenchArmArgs {
  std::optional<std::string> suite;
  std::optional<double> seeds;
  TrackingArgs tracking;
};

int runBenchArm(const BenchArmArgs& args) {
  const sim::BenchSuite suite = asUsage([&] { return sim::parseBenchSuite(args.suite.value_or("clean")); });
  // The clean suite: every motion × speed × seeds 1..N, 20 s each; N = 2 gives 72 trials, like
  // the paper's 60 samples of everyday and extreme motions. More seeds, more mounting draws.
  if (suite == sim::BenchSuite::kDisturbed && args.seeds) {
    throw UsageError("--seeds goes with --suite clean or hard-iron (the disturbed suite's trials are fixed)");
  }
  const double seeds_value = args.seeds.value_or(2.0);
  if (!(seeds_value >= 1.0 && seeds_value <= 100.0 && seeds_value == std::floor(seeds_value))) {
    throw UsageError("--seeds: expected a whole number in [1, 100]");
  }
  const auto seed_count = static_cast<unsigned>(seeds_value);
  const std::vector<sim::BenchTrial> trials = sim::benchSuite(suite, seed_count);
  ArmTrackingParams params = trackingParams(args.tracking);
  std::vector<std::string> names = args.tracking.filter.names;
  if (names.empty()) names = kDefaultFilters;
  const char* side = params.geometry.side == ArmSide::kRight ? "right" : "left";
  const char* lever = params.lever_arm_alignment ? "on" : "off";
  if (suite == sim::BenchSuite::kDisturbed) {
    const auto [shortest, longest] = std::minmax_element(
        trials.begin(), trials.end(), [](const auto& a, const auto& b) { return a.motion.duration_s < b.motion.duration_s; });
    std::printf("arm suite disturbed: %zu trials of %.0f-%.0f s, one heading-turning magnetic disturbance each, %s arm "
                "l_u = %.2f m, l_f = %.2f m, lever-arm alignment %s\n",
                trials.size(), shortest->motion.duration_s, longest->motion.duration_s, side, params.geometry.upper_arm_length_m, params.geometry.forearm_length_m, lever);
  } else {
    std::printf("arm suite%s: %zu motions x 3 speeds x %u seeds, %.0f s each, %s arm l_u = %.2f m, l_f = %.2f m, "
                "lever-arm alignment %s\n",
                suite == sim::BenchSuite::kHardIron ? " hard-iron (3 uT, uncalibrated)" : "", sim::kAllMotions.size(),
                seed_count, trials.front().motion.duration_s, side, params.geometry.upper_arm_length_m,
                params.geometry.forearm_length_m, lever);
  }
  std::fflush(stdout);  // the header before the progress line when both go to one terminal
  Progress progress("bench arm: trial", trials.size() * names.size());
  for (std::size_t f = 0; f < names.size(); ++f) {
    params.filter_name = names[f];
    if (suite == sim::BenchSuite::kDisturbed) {
      printDisturbedSuite(trials, params, progress, f * trials.size());
    } else {
      printRmseSuite(trials, params, progress, f * trials.size());
    }
  }
  if (suite != sim::BenchSuite::kDisturbed) {
    std::printf("\n%-34s %8.2f %8.2f   (Section IV, against Xsens MVN)\n", "paper's reported RMSE", 4.0, 10.0);
  }
  return 0;
}

}  // namespace

void addBenchArm(CLI::App& bench, Commands& commands) {
  auto args = std::make_shared<BenchArmArgs>();
  CLI::App* command = bench.add_subcommand("arm", "the whole arm tracked over the simulated suites, per filter");
  command->footer(
      "Tracks the fixed simulated suite (every motion x speed x seeds 1..N, 20 s each) with each filter\n"
      "and prints elbow / wrist RMSE (cm), upper-arm and elbow-angle RMSE (deg) per motion, per speed\n"
      "and overall, beside the paper's 4 / 10 cm. hard-iron is that suite with 3 uT of hard iron the\n"
      "tracking is not told of. disturbed runs 16 fixed trials (35-37 s), each with one magnetic\n"
      "disturbance that turns the field's heading at a nearly constant norm (5-40 uT, 0.2-2 s ramps,\n"
      "1.5-20 s or staying; some with trunk sway and hard iron up to 5 uT) and prints per trial and in\n"
      "the mean the elbow / wrist RMSE and the heading deflection (deg): its peak during the\n"
      "disturbance and what is left 1, 2 and 5 s after it has gone (and at the end).\n"
      "Every suite also prints whether the covariance is honest against the truth, over the samples\n"
      "after G is fixed: the attitude NEES mean (3 dof: 3 when honest) and the percentage of samples\n"
      "whose heading error is within +-2 sigma (95.4 when honest); '-' for a filter without one.");
  command->add_option("--suite", args->suite, "the suite (default clean)")->type_name("clean|disturbed|hard-iron");
  addNumber(*command, "--seeds", args->seeds, "N", "clean and hard-iron: seeds 1..N (default 2)");
  addTrackingOptions(*command, args->tracking, FilterCount::kEach, kDefaultFilters);
  commands.push_back({command, [args] { return runBenchArm(*args); }});
}

}  // namespace armtracker::cli
