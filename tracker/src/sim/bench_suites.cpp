#include "armtracker/sim/bench_suites.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "armtracker/conventions.hpp"

namespace armtracker::sim {

namespace {

struct SuiteEntry {
  BenchSuite suite;
  std::string_view name;
};

constexpr std::array<SuiteEntry, 3> kSuiteNames = {{
    {BenchSuite::kClean, "clean"},
    {BenchSuite::kDisturbed, "disturbed"},
    {BenchSuite::kHardIron, "hard-iron"},
}};

// One trial of the disturbed suite. The values span the issue's ranges ("objects of several µT
// to tens of µT, on/off over 0.2–2 s, lasting 1–20 s, and ones that stay, uncalibrated hard
// iron up to 5 µT, a trunk that sways a few degrees"), both signs of the turn, every motion.
struct DisturbedRow {
  Motion motion;
  Speed speed;
  unsigned seed;
  double field_ut;     // signed: the side the heading turns to
  double onset_s;
  double duration_s;   // MagDisturbance::kStays: to the end
  double ramp_s;
  double sway_deg;     // peak trunk tilt; 0 = still
  double sway_hz;
  double hard_iron_ut;
};

constexpr double kStays = MagDisturbance::kStays;

constexpr std::array<DisturbedRow, 16> kDisturbedRows = {{
    {Motion::kReachForward, Speed::kMedium, 11, 5.0, 10.0, 5.0, 0.2, 0.0, 0.3, 1.0},
    {Motion::kShoulderAbduction, Speed::kSlow, 12, 8.0, 10.0, 10.0, 1.0, 0.0, 0.3, 1.0},
    {Motion::kPickingUpObject, Speed::kMedium, 13, 15.0, 9.0, 3.0, 0.5, 3.0, 0.25, 1.0},
    {Motion::kGivingDirections, Speed::kRapid, 14, -20.0, 10.0, 1.5, 0.2, 0.0, 0.3, 3.0},
    {Motion::kHyperflexionExtension, Speed::kSlow, 15, 25.0, 8.0, 20.0, 2.0, 0.0, 0.3, 1.0},
    {Motion::kHandToMouth, Speed::kMedium, 16, -10.0, 12.0, 8.0, 1.5, 2.0, 0.4, 5.0},
    {Motion::kReachUp, Speed::kRapid, 17, 40.0, 10.0, 2.0, 0.5, 0.0, 0.3, 1.0},
    {Motion::kElbowFlexionExtension, Speed::kSlow, 18, -30.0, 10.0, 15.0, 2.0, 4.0, 0.2, 3.0},
    {Motion::kFullElbowFlexion, Speed::kMedium, 19, 12.0, 11.0, 6.0, 0.3, 0.0, 0.3, 5.0},
    {Motion::kReachSideways, Speed::kSlow, 20, -6.0, 9.0, 12.0, 1.0, 3.0, 0.5, 1.0},
    {Motion::kHyperabductionAdduction, Speed::kMedium, 21, 35.0, 10.0, 4.0, 1.0, 0.0, 0.3, 1.0},
    {Motion::kShoulderFlexion, Speed::kRapid, 22, -15.0, 10.0, 20.0, 0.2, 2.0, 0.35, 3.0},
    {Motion::kReachForward, Speed::kSlow, 23, 20.0, 10.0, kStays, 1.0, 0.0, 0.3, 1.0},
    {Motion::kShoulderAbduction, Speed::kMedium, 24, -12.0, 10.0, kStays, 2.0, 3.0, 0.3, 5.0},
    {Motion::kPickingUpObject, Speed::kRapid, 25, -40.0, 10.0, 10.0, 2.0, 0.0, 0.3, 1.0},
    {Motion::kHandToMouth, Speed::kSlow, 26, 9.0, 10.0, 1.5, 0.5, 4.0, 0.45, 1.0},
}};

// Trials last at least this long, and run on at least kAfterS once the field is gone.
constexpr double kDisturbedTrialS = 35.0;
constexpr double kAfterS = 7.0;

BenchTrial disturbedTrial(const DisturbedRow& row) {
  BenchTrial trial;
  trial.motion.motion = row.motion;
  trial.motion.speed = row.speed;
  trial.motion.seed = row.seed;
  trial.sensors.mag_hard_iron_ut = row.hard_iron_ut;
  trial.sensors.mag_disturbances.push_back(headingTurningDisturbance(
      earthField_G_ut(trial.sensors), row.field_ut, row.onset_s, row.duration_s, row.ramp_s));
  const MagDisturbance& disturbance = trial.sensors.mag_disturbances.front();
  trial.motion.duration_s = disturbance.stays() ? kDisturbedTrialS : std::max(kDisturbedTrialS, disturbance.end_s() + kAfterS);
  if (row.sway_deg > 0.0) {
    // Tilts sideways and forward, a smaller twist about the vertical, out of phase, from the
    // end of the T-pose on (so that the T-pose stays still).
    const double amplitude_rad = row.sway_deg * kRadPerDeg;
    trial.trunk_sway.amplitude_rad = {amplitude_rad, 0.7 * amplitude_rad, 0.5 * amplitude_rad};
    trial.trunk_sway.phase_rad = {0.0, 1.3, 2.1};
    trial.trunk_sway.frequency_hz = row.sway_hz;
    trial.trunk_sway.start_s = trial.motion.tpose_s;
  }
  return trial;
}

}  // namespace

std::string_view benchSuiteName(BenchSuite suite) {
  for (const SuiteEntry& entry : kSuiteNames) {
    if (entry.suite == suite) return entry.name;
  }
  throw std::invalid_argument("BenchSuite = " + std::to_string(static_cast<int>(suite)) + ", not a valid suite");
}

std::string benchSuiteNames() {
  std::string names;
  for (const SuiteEntry& entry : kSuiteNames) {
    if (!names.empty()) names += ", ";
    names += entry.name;
  }
  return names;
}

BenchSuite parseBenchSuite(std::string_view name) {
  for (const SuiteEntry& entry : kSuiteNames) {
    if (entry.name == name) return entry.suite;
  }
  throw std::invalid_argument("suite '" + std::string(name) + "' is unknown, expected one of: " + benchSuiteNames());
}

ArmTrajectory BenchTrial::trajectory() const {
  ArmTrajectory out(motion);
  out.setTrunkSway(trunk_sway);
  return out;
}

std::vector<BenchTrial> benchSuite(BenchSuite suite, unsigned seed_count) {
  std::vector<BenchTrial> trials;
  if (suite == BenchSuite::kDisturbed) {
    for (const DisturbedRow& row : kDisturbedRows) trials.push_back(disturbedTrial(row));
    return trials;
  }
  if (seed_count < 1 || seed_count > 100) {
    throw std::invalid_argument("benchSuite: seed_count = " + std::to_string(seed_count) + ", expected [1, 100]");
  }
  constexpr double kCleanTrialS = 20.0;
  constexpr double kUncalibratedHardIronUt = 3.0;
  for (const Motion motion : kAllMotions) {
    for (const Speed speed : kAllSpeeds) {
      for (unsigned seed = 1; seed <= seed_count; ++seed) {
        BenchTrial trial;
        trial.motion.motion = motion;
        trial.motion.speed = speed;
        trial.motion.duration_s = kCleanTrialS;
        trial.motion.seed = seed;
        if (suite == BenchSuite::kHardIron) trial.sensors.mag_hard_iron_ut = kUncalibratedHardIronUt;
        trials.push_back(trial);
      }
    }
  }
  return trials;
}

std::vector<SimSample> simulateTrial(const BenchTrial& trial, const ArmGeometry& geometry) {
  return simulate(trial.trajectory(), trial.sensors, geometry, trial.motion.duration_s, trial.motion.seed);
}

}  // namespace armtracker::sim
