// armtracker simulate: a recording of a simulated arm motion, or of a simulated patient doing an
// exercise (sim/patient.hpp), with its truth.
#include <cstdio>
#include <memory>
#include <optional>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/patient.hpp"
#include "armtracker/sim/range_check.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/io/sensor_params_io.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "exercise_options.hpp"
#include "option_checks.hpp"
#include "tracking_options.hpp"

namespace armtracker::cli {

namespace {

struct SimulateArgs {
  std::optional<std::string> motion;
  std::optional<std::string> speed;
  std::optional<double> seconds;
  std::string out;
  ArmGeometry geometry;
  std::optional<std::string> sensor_params_file;
  std::optional<std::string> exercise;
  std::optional<double> impairment;
  ExerciseArgs exercise_options;
};

int runSimulate(const SimulateArgs& args) {
  const ExerciseArgs& exercise_options = args.exercise_options;
  if (args.exercise && args.motion) throw UsageError("give --motion NAME or --exercise NAME, not both");
  if (!args.exercise && !args.motion) throw UsageError("give --motion NAME or --exercise NAME");
  if (args.exercise && args.speed) throw UsageError("--speed goes with --motion (a patient keeps its own pace)");
  if (!args.exercise) {
    for (const auto& [option, given] : {std::pair{"--impairment", args.impairment.has_value()},
                                        std::pair{"--level", exercise_options.level.has_value()},
                                        std::pair{"--movement", exercise_options.movement.has_value()},
                                        std::pair{"--shape", exercise_options.shape.has_value()}}) {
      if (given) throw UsageError(std::string(option) + " goes with --exercise NAME");
    }
  }
  const ArmGeometry geometry = args.geometry;
  asUsage([&] {
    geometry.validate();
    return 0;
  });
  sim::SensorModelParams sensors;
  if (const auto& file = args.sensor_params_file) {
    try {
      io::loadSensorParams(*file, sensors);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }

  std::string what;
  unsigned seed = 1;
  std::optional<sim::ArmTrajectory> trajectory;
  double duration_s = 0.0;
  if (args.exercise) {
    const exercise::ExerciseConfig config = exerciseConfig(exercise_options, *args.exercise, geometry);
    if (config.kind == exercise::ExerciseKind::kReach && args.seconds) {
      throw UsageError("--seconds goes with --exercise rom or path: a reach recording lasts until its targets are done");
    }
    sim::PatientParams patient;
    patient.impairment = args.impairment.value_or(0.0);
    if (!(patient.impairment >= 0.0 && patient.impairment <= 1.0)) {
      throw UsageError("--impairment: expected a number in [0, 1] (0 = unimpaired)");
    }
    patient.duration_s = args.seconds.value_or(40.0);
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
    spec.motion = asUsage([&] { return sim::parseMotion(*args.motion); });
    spec.speed = asUsage([&] { return sim::parseSpeed(args.speed.value_or("medium")); });
    spec.duration_s = args.seconds.value_or(30.0);
    const double seed_value = exercise_options.seed.value_or(1.0);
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
  io::writeArmRecording(args.out, sim::toRecording(samples));
  std::fprintf(stderr, "%s: %zu samples of %s, seed %u, at %.0f Hz\n", args.out.c_str(), samples.size(), what.c_str(), seed,
               sensors.rate_hz);
  return 0;
}

}  // namespace

void addSimulate(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* command = app.add_subcommand("simulate", "write a simulated arm-motion recording with its truth");
  command->footer(
      "Simulates a right arm (a UM7-class IMU on the upper arm at 100 Hz and the elbow potentiometer's\n"
      "ADC counts) through a motion that starts with a still T-pose, and writes it in the recording\n"
      "format (docs/streaming-and-formats.md) with the truth: upper-arm orientation in the T-pose frame\n"
      "G, elbow angle, elbow and wrist positions.\n"
      "With --exercise a simulated patient does the exercise (docs/exercises.md): reach touches the\n"
      "targets that `exercise reach --seed N --level N` places (the same seed and level), paced by that\n"
      "scorer's logic on its own arm (reaction time, minimum-jerk reaches, some overshoot and correction,\n"
      "holding inside each target); rom sweeps --movement toward its normal range; path traces --shape.\n"
      "motions: " + sim::motionNames() + "\nspeeds: " + sim::speedNames());
  command->add_option("--motion", args->motion, "the motion simulated (below)")->type_name("NAME");
  command->add_option("--speed", args->speed, "with --motion: its speed (default medium)")->type_name("slow|medium|rapid");
  addNumber(*command, "--seconds", args->seconds, "S",
            "the recording's length (default 30; with --exercise rom or path 40; reach ends 1 s\n"
            "after its last target)");
  command->add_option("--out", args->out, "the recording written")->type_name("REC.csv")->required();
  addGeometryOptions(*command, args->geometry);
  command
      ->add_option("--sensor-params", args->sensor_params_file,
                   "the sensor model: 'name = value' lines naming SensorModelParams fields;\n"
                   "mag_disturbance = START DURATION X Y Z [RAMP] adds an episode: a field (uT, in G)\n"
                   "from START for DURATION s, or 'stays' to the end, rising and falling over RAMP s,\n"
                   "default 0, at most DURATION/2")
      ->type_name("FILE");
  command->add_option("--exercise", args->exercise, "a simulated patient doing this exercise instead of --motion")
      ->type_name("reach|rom|path");
  addNumber(*command, "--impairment", args->impairment,
            "F", "with --exercise: 0..1 (default 0) shrinks the joint ranges, slows the moves and adds a tremor");
  addExerciseOptions(*command, args->exercise_options);
  commands.push_back({command, [args] { return runSimulate(*args); }});
}

}  // namespace armtracker::cli
