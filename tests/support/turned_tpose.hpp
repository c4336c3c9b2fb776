#pragma once
// A recording for the yaw reset's tests (docs/tracking.md, "Yaw reset"): the still T-pose that
// defines G (0-4 s), a reach forward, then the T-pose again from 7 s to 11.5 s with the person
// turned 40° about the vertical (the plane of elevation moved by 40°), as when someone has
// turned round or G's heading has drifted: the estimate is right, but the arm's heading in G is
// 40° where the person means the T-pose, 0. kTurnedTPoseResetS falls in that second T-pose.
#include "armtracker/conventions.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"

namespace armtracker::test {

inline constexpr double kTurnedTPoseResetS = 9.0;

inline ArmRecording turnedTPoseRecording(unsigned seed) {
  const double deg = kRadPerDeg;
  const sim::JointPose tpose{0.0, 90.0 * deg, 0.0, 5.0 * deg};
  const sim::JointPose reach{90.0 * deg, 80.0 * deg, 0.0, 40.0 * deg};
  const sim::JointPose turned{40.0 * deg, 90.0 * deg, 0.0, 5.0 * deg};
  const std::vector<sim::ViaPose> via = {{0.0, tpose}, {4.0, tpose}, {5.5, reach}, {7.0, turned}, {11.5, turned}};
  return sim::toRecording(sim::simulate(sim::ArmTrajectory(via), sim::SensorModelParams{}, ArmGeometry{}, 12.0, seed));
}

}  // namespace armtracker::test
