#pragma once
// The simulated suites of `armtracker bench arm --suite NAME` (docs/filters-and-results.md),
// defined here so that tests can run the same trials. Each is a fixed list: the motions, the
// seeds (one seed draws a trial's motion and its sensor instance) and the sensor parameters
// are constants, chosen for the physics they exercise and never from any filter's results.
//   clean      every motion × speed × seeds 1..N, 20 s each, the default sensor model.
//   hard-iron  the clean suite with 3 µT of residual hard iron (mag_hard_iron_ut, which the
//              tracking is not told of: no magnetometer calibration).
//   disturbed  16 trials of 35–37 s, each with one magnetic disturbance that turns the
//              field's heading at a nearly constant norm (headingTurningDisturbance): 5–40 µT,
//              rising and falling over 0.2–2 s, lasting 1.5–20 s, two that stay to the end;
//              some with trunk sway (2–4°) and hard iron up to 5 µT. The disturbance starts at
//              8–12 s (after the T-pose and a few seconds of motion) and the trial runs on at
//              least 7 s after it has gone, so eval::headingDeflection has its 1, 2 and 5 s.
#include <string>
#include <string_view>
#include <vector>

#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"

namespace armtracker::sim {

enum class BenchSuite { kClean, kDisturbed, kHardIron };

// Command-line names "clean", "disturbed", "hard-iron"; parseBenchSuite throws
// std::invalid_argument naming the text and listing the valid names.
std::string_view benchSuiteName(BenchSuite suite);
BenchSuite parseBenchSuite(std::string_view name);
std::string benchSuiteNames();

struct BenchTrial {
  MotionSpec motion;            // its seed also draws the sensor instance
  TrunkSway trunk_sway;         // all amplitudes 0 = a still trunk
  SensorModelParams sensors;    // the disturbed suite's one disturbance is mag_disturbances[0]
  // The motion with its trunk sway.
  ArmTrajectory trajectory() const;
};

// The suite's trials in a fixed order. seed_count (the clean and hard-iron suites' N, [1, 100])
// is ignored by the disturbed suite, whose trials are fixed.
std::vector<BenchTrial> benchSuite(BenchSuite suite, unsigned seed_count);

// simulate() of the trial: its trajectory, sensors and duration, seeded by motion.seed.
std::vector<SimSample> simulateTrial(const BenchTrial& trial, const ArmGeometry& geometry);

}  // namespace armtracker::sim
