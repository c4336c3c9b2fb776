// The simulated patient (sim/patient.hpp) against the exercises' own scorers: recordings of it
// tracked as `armtracker exercise` tracks them, the inverse kinematics it aims with, and the
// pass-through via-poses and tremor it adds to the trajectory.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "armtracker/conventions.hpp"
#include "armtracker/sim/patient.hpp"
#include "exercise/sim_support.hpp"

using namespace armtracker;

namespace {

ArmRecording patientRecording(const exercise::ExerciseConfig& config, const sim::PatientParams& params) {
  const sim::PatientMotion motion = sim::patientMotion(config, params);
  return sim::toRecording(
      sim::simulate(motion.trajectory, sim::SensorModelParams{}, config.geometry, motion.duration_s, params.seed));
}

exercise::ExerciseConfig configFor(exercise::ExerciseKind kind, int level, unsigned seed) {
  exercise::ExerciseConfig config;
  config.kind = kind;
  config.level = level;
  config.seed = seed;
  return config;
}

}  // namespace

TEST_CASE("patient: the wrist pose puts the wrist on every reachable point, and stops short within the limits (seed 11)") {
  const ArmGeometry geometry;
  const double reach_m = geometry.upper_arm_length_m + geometry.forearm_length_m;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> plane(-kPi, kPi), cos_elevation(-1.0, 1.0), distance(0.3, 0.98);
  for (int i = 0; i < 500; ++i) {
    const double phi = plane(rng), c = cos_elevation(rng), s = std::sqrt(1.0 - c * c);
    const Eigen::Vector3d target = distance(rng) * reach_m * Eigen::Vector3d(s * std::cos(phi), s * std::sin(phi), -c);
    const sim::WristPoseSolution solution = sim::poseForWrist(target, geometry);
    INFO("target " << i << " at " << target.transpose());
    REQUIRE(solution.reached);
    CHECK((sim::wristOf(solution.pose, geometry) - target).norm() < 1e-9);  // exact up to rounding
  }
  // Impairment 0.6 limits the elevation to 99° and the elbow to [40.5°, 123°] (f = 0.55).
  const sim::JointLimits limits = sim::patientLimits(0.6);
  CHECK(limits.elevation_max_rad * kDegPerRad == doctest::Approx(99.0));
  CHECK(limits.elbow_min_rad * kDegPerRad == doctest::Approx(40.5));
  CHECK(limits.elbow_max_rad * kDegPerRad == doctest::Approx(123.0));
  const Eigen::Vector3d overhead(0.0, 0.1, 0.45), far(0.0, 0.54, 0.0);
  for (const Eigen::Vector3d& target : {overhead, far}) {
    const sim::WristPoseSolution solution = sim::poseForWrist(target, geometry, limits);
    CHECK_FALSE(solution.reached);
    CHECK(solution.pose.elevation_rad <= limits.elevation_max_rad);
    CHECK(solution.pose.elbow_rad >= limits.elbow_min_rad);
    CHECK((sim::wristOf(solution.pose, geometry) - target).norm() > 0.02);
  }
  ArmGeometry left;
  left.side = ArmSide::kLeft;
  CHECK_THROWS_WITH_AS(sim::poseForWrist(far, left), doctest::Contains("ArmGeometry.side = left"), std::invalid_argument);
}

TEST_CASE("patient: pass-through via-poses move at constant speed through a straight chain, a tremor starts after the T-pose") {
  std::vector<sim::ViaPose> via;
  for (int i = 0; i <= 4; ++i) {
    via.push_back({static_cast<double>(i), {0.0, 0.5, 0.0, (10.0 + 10.0 * i) * kRadPerDeg}, i > 0 && i < 4});
  }
  sim::ArmTrajectory trajectory(via);
  // Between two pass-through via-poses on a line the quintic Hermite is the line.
  CHECK(trajectory.elbow_rad(1.5) * kDegPerRad == doctest::Approx(25.0).epsilon(1e-12));
  CHECK(trajectory.elbow_rad(2.25) * kDegPerRad == doctest::Approx(32.5).epsilon(1e-12));
  CHECK(trajectory.nextRestTime_s(0.5) == 4.0);  // the first via-pose at rest after 0.5 s
  CHECK(trajectory.nextRestTime_s(4.5) == 4.5);
  sim::Tremor tremor;
  tremor.swing_amplitude_rad = 0.05;
  tremor.elbow_amplitude_rad = 0.05;
  tremor.start_s = 2.0;
  tremor.phase_rad = {0.3, 0.6, 0.9, 1.2};
  const sim::ArmTrajectory plain = trajectory;
  trajectory.setTremor(tremor);
  CHECK(trajectory.elbow_rad(1.9) == plain.elbow_rad(1.9));  // nothing before its start
  const double shake_deg = std::abs(trajectory.elbow_rad(3.5) - plain.elbow_rad(3.5)) * kDegPerRad;
  CHECK(shake_deg == doctest::Approx(0.05 * std::abs(std::sin(2.0 * kPi * 5.0 * 1.5 + 1.2)) * kDegPerRad).epsilon(1e-9));
  tremor.frequency_hz = 0.0;
  CHECK_THROWS_WITH_AS(trajectory.setTremor(tremor), doctest::Contains("Tremor.frequency_hz = 0"), std::invalid_argument);
}

TEST_CASE("patient: reach touches its own targets unimpaired, fewer impaired (tracked, levels 1-3, seeds 1-3)") {
  int touched[2] = {0, 0}, shown = 0;
  const double impairments[2] = {0.0, 0.6};
  for (int level = 1; level <= 3; ++level) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const exercise::ExerciseConfig config = configFor(exercise::ExerciseKind::kReach, level, seed);
      for (int k = 0; k < 2; ++k) {
        sim::PatientParams params;
        params.impairment = impairments[k];
        params.seed = seed;
        const exercise::ExerciseSession session = test::runTracked(patientRecording(config, params), config);
        const auto& reach = *session.reach();
        MESSAGE("level " << level << " seed " << seed << " impairment " << impairments[k] << ": "
                         << reach.touchedCount() << "/" << reach.results().size() << " touched");
        touched[k] += reach.touchedCount();
        if (k == 0) shown += static_cast<int>(reach.results().size());
      }
    }
  }
  MESSAGE("touched: unimpaired " << touched[0] << "/" << shown << ", impairment 0.6 " << touched[1] << "/" << shown);
  CHECK(touched[0] >= 0.85 * shown);  // the target
  CHECK(touched[1] <= touched[0] - 0.08 * shown);  // measured 100 % against 84 % over levels 1-3, seeds 1-5
}

TEST_CASE("patient: rom maxima shrink with impairment (tracked, seed 4)") {
  struct Case {
    exercise::RomMovement movement;
    double (*max_deg)(const exercise::RomExtremes&);
    double unimpaired_min_deg;
    double shrink_deg;  // the least drop at 0.6
  };
  const Case cases[] = {
      {exercise::RomMovement::kShoulderFlexion, [](const exercise::RomExtremes& e) { return e.flexion_max_deg; }, 160.0, 60.0},
      {exercise::RomMovement::kShoulderAbduction, [](const exercise::RomExtremes& e) { return e.abduction_max_deg; }, 160.0, 60.0},
      {exercise::RomMovement::kElbowFlexion, [](const exercise::RomExtremes& e) { return e.elbow_flexion_max_deg; }, 140.0, 20.0},
  };
  for (const Case& c : cases) {
    exercise::ExerciseConfig config = configFor(exercise::ExerciseKind::kRangeOfMotion, 2, 4);
    config.movement = c.movement;
    double max_deg[2];
    int reps[2];
    for (int k = 0; k < 2; ++k) {
      sim::PatientParams params;
      params.impairment = k == 0 ? 0.0 : 0.6;
      params.seed = 4;
      params.duration_s = 30.0;
      const exercise::ExerciseSession session = test::runTracked(patientRecording(config, params), config);
      max_deg[k] = c.max_deg(session.summary().rom);
      reps[k] = session.summary().repetitions;
    }
    MESSAGE(exercise::romMovementName(c.movement) << ": max " << max_deg[0] << "° unimpaired (" << reps[0]
                                                   << " reps), " << max_deg[1] << "° at 0.6 (" << reps[1] << " reps)");
    CHECK(max_deg[0] >= c.unimpaired_min_deg);  // 93-100 % of 175° (150° elbow), less the tracking's error
    // At 0.6 the limits shrink by 81° (shoulder) and 27° (elbow): measured drops 72° and 25°.
    CHECK(max_deg[1] <= max_deg[0] - c.shrink_deg);
    CHECK(reps[0] >= 4);
  }
}

TEST_CASE("patient: path traced close to the path unimpaired (truth and tracked, level 1)") {
  for (const exercise::PathShape shape :
       {exercise::PathShape::kCircle, exercise::PathShape::kFigureEight, exercise::PathShape::kLine}) {
    exercise::ExerciseConfig config = configFor(exercise::ExerciseKind::kPathFollowing, 1, 1);
    config.shape = shape;
    sim::PatientParams params;
    params.duration_s = 25.0;
    const sim::PatientMotion motion = sim::patientMotion(config, params);
    const ArmRecording recording = patientRecording(config, params);
    // While tracing: from the first via-pose passed through (the arm on the path since the one
    // before it) on; before it the arm comes from the T-pose.
    double trace_from_s = 0.0;
    for (const sim::ViaPose& via : motion.trajectory.viaPoses()) {
      if (via.pass_through) break;
      trace_from_s = via.t_s;
    }
    const auto tracingRms_m = [trace_from_s](const exercise::ExerciseSession& session) {
      double sum_m2 = 0.0;
      int n = 0;
      for (const exercise::ExerciseSampleRecord& r : session.samples()) {
        if (r.t_s < trace_from_s) continue;
        sum_m2 += r.deviation_m * r.deviation_m;
        ++n;
      }
      return std::sqrt(sum_m2 / n);
    };
    const exercise::ExerciseSession truth = test::runTruth(recording, config);
    const exercise::ExerciseSession tracked = test::runTracked(recording, config);
    const double truth_rms_m = tracingRms_m(truth), tracked_rms_m = tracingRms_m(tracked);
    MESSAGE(std::string(exercise::pathShapeName(shape)) << " from " << trace_from_s << " s: truth RMS " << truth_rms_m * 1e3
                                           << " mm, tracked RMS " << tracked_rms_m * 1e3 << " mm, "
                                           << 100.0 * tracked.summary().path_stats.withinFraction()
                                           << " % of the whole session within 60 mm, " << tracked.summary().repetitions
                                           << " reps");
    CHECK(truth_rms_m < 0.001);    // 64 via-poses a lap, interpolated in joint space: measured ≤ 0.03 mm
    CHECK(tracked_rms_m < 0.015);  // plus the tracking's wrist error: measured 4.7-6.2 mm
    CHECK(tracked.summary().path_stats.withinFraction() >= 0.8);
    CHECK(tracked.summary().repetitions >= 2);
  }
}
