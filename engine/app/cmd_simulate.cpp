// armtracker simulate: a recording of a simulated arm motion, or of a simulated patient doing an
// exercise (sim/patient.hpp), with its truth.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/patient.hpp"
#include "armtracker/sim/range_check.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/sim/sensor_params_io.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "cli_args.hpp"
#include "commands.hpp"
#include "exercise_options.hpp"

namespace armtracker::cli {

int runSimulate(const std::vector<std::string>& words) {
  std::vector<std::string> options = {"--motion",  "--speed",   "--seconds",       "--seed",      "--out",
                                      "--upper-arm", "--forearm", "--sensor-params", "--exercise", "--impairment"};
  options.insert(options.end(), kExerciseOptions.begin(), kExerciseOptions.end());
  const Args args(words, options, {});
  if (args.helpRequested()) {
    printUsage("simulate", SharedOptions::kNone);
    std::printf("motions: %s\nspeeds: %s\n", sim::motionNames().c_str(), sim::speedNames().c_str());
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  const auto exercise_name = args.value("--exercise");
  if (exercise_name && args.has("--motion")) throw UsageError("give --motion NAME or --exercise NAME, not both");
  if (exercise_name && args.has("--speed")) throw UsageError("--speed goes with --motion (a patient keeps its own pace)");
  if (!exercise_name) {
    for (const char* option : {"--impairment", "--level", "--movement", "--shape"}) {
      if (args.has(option)) throw UsageError(std::string(option) + " goes with --exercise NAME");
    }
  }
  const std::string out = args.required("--out");
  ArmGeometry geometry;
  geometry.upper_arm_length_m = args.number("--upper-arm", geometry.upper_arm_length_m);
  geometry.forearm_length_m = args.number("--forearm", geometry.forearm_length_m);
  asUsage([&] {
    geometry.validate();
    return 0;
  });
  sim::SensorModelParams sensors;
  if (const auto file = args.value("--sensor-params")) {
    try {
      sim::loadSensorParams(*file, sensors);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }

  std::string what;
  unsigned seed = 1;
  std::optional<sim::ArmTrajectory> trajectory;
  double duration_s = 0.0;
  if (exercise_name) {
    const exercise::ExerciseConfig config = exerciseConfigFromArgs(args, *exercise_name, geometry);
    if (config.kind == exercise::ExerciseKind::kReach && args.has("--seconds")) {
      throw UsageError("--seconds goes with --exercise rom or path: a reach recording lasts until its targets are done");
    }
    sim::PatientParams patient;
    patient.impairment = args.number("--impairment", 0.0);
    if (!(patient.impairment >= 0.0 && patient.impairment <= 1.0)) {
      throw UsageError("--impairment: expected a number in [0, 1] (0 = unimpaired)");
    }
    patient.duration_s = args.number("--seconds", 40.0);
    if (!(patient.duration_s > 0.0 && patient.duration_s <= 1e5)) throw UsageError("--seconds: expected a number in (0, 1e5]");
    patient.seed = config.seed;
    patient.session_start_s = ArmTrackingParams{}.tpose_alignment_s;  // as `exercise --replay` scores it
    patient.sample_rate_hz = sensors.rate_hz;
    seed = config.seed;
    sim::PatientMotion motion = asUsage([&] { return sim::patientMotion(config, patient); });
    trajectory = std::move(motion.trajectory);
    duration_s = motion.duration_s;
    what = std::string("a patient doing ") + exercise::exerciseKindName(config.kind) + " level " +
           std::to_string(config.level) + ", impairment " + sim::shortestNumber(patient.impairment);
  } else {
    sim::MotionSpec spec;
    spec.motion = asUsage([&] { return sim::parseMotion(args.required("--motion")); });
    spec.speed = asUsage([&] { return sim::parseSpeed(args.value("--speed").value_or("medium")); });
    spec.duration_s = args.number("--seconds", 30.0);
    const double seed_value = args.number("--seed", 1.0);
    if (!(seed_value >= 0.0 && seed_value <= 4294967295.0) ||
        seed_value != static_cast<double>(static_cast<unsigned>(seed_value))) {
      throw UsageError("--seed: expected a whole number in [0, 4294967295]");
    }
    spec.seed = seed = static_cast<unsigned>(seed_value);
    trajectory = asUsage([&] { return sim::ArmTrajectory(spec); });
    duration_s = spec.duration_s;
    what = std::string(sim::motionName(spec.motion)) + " (" + std::string(sim::speedName(spec.speed)) + ")";
  }
  const auto samples = asUsage([&] { return sim::simulate(*trajectory, sensors, geometry, duration_s, seed); });
  io::writeArmRecording(out, sim::toRecording(samples));
  std::fprintf(stderr, "%s: %zu samples of %s, seed %u, at %.0f Hz\n", out.c_str(), samples.size(), what.c_str(), seed,
               sensors.rate_hz);
  return 0;
}

}  // namespace armtracker::cli
