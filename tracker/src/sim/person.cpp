#include "armtracker/sim/person.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "armtracker/sim/range_check.hpp"
#include "armtracker/conventions.hpp"

namespace armtracker::sim {

namespace {

JointPose poseDeg(double plane_deg, double elevation_deg, double axial_deg, double elbow_deg) {
  return {plane_deg * kRadPerDeg, elevation_deg * kRadPerDeg, axial_deg * kRadPerDeg, elbow_deg * kRadPerDeg};
}

}  // namespace

std::string_view personCueName(PersonCue cue) {
  switch (cue) {
    case PersonCue::kFreeMotion: return "free motion";
    case PersonCue::kHoldStill: return "hold still";
    case PersonCue::kElbowExtended: return "elbow extended";
    case PersonCue::kElbowFlexed: return "elbow flexed";
    case PersonCue::kTurnEveryWay: return "turn every way";
    case PersonCue::kTPose: return "T-pose";
  }
  return "?";
}

void PersonParams::validate() const {
  requireFiniteIn("PersonParams", "reaction_s", reaction_s, 0.0, 10.0, "s");
  requireFiniteIn("PersonParams", "move_base_s", move_base_s, 0.1, 10.0, "s");
  requireFiniteIn("PersonParams", "move_rate_rad_s", move_rate_rad_s, 1e-6, 10.0, "rad/s");
  requireFiniteIn("PersonParams", "turn_rate_rad_s", turn_rate_rad_s, 1e-6, 10.0, "rad/s");
  requireFiniteIn("PersonParams", "turn_min_s", turn_min_s, 0.2, 20.0, "s");
  requireFiniteIn("PersonParams", "turn_hold_s", turn_hold_s, 0.0, 5.0, "s");
  requireFiniteIn("PersonParams", "turn_cycles", turn_cycles, 1.0, 100.0, "");
  requireFiniteIn("PersonParams", "flexed_elbow_deg", flexed_elbow_deg, 0.0, kElbowMaxRad * kDegPerRad, "deg");
  requireFiniteIn("PersonParams", "tpose_elbow_deg", tpose_elbow_deg, 0.0, kElbowMaxRad * kDegPerRad, "deg");
}

double poseDistance_rad(const JointPose& from, const JointPose& to) {
  // The interpolated coordinates are the swing σ = β(cos φ, sin φ), γ and θ (arm_motion.hpp).
  const Eigen::Vector2d swing_from = from.elevation_rad * Eigen::Vector2d(std::cos(from.plane_rad), std::sin(from.plane_rad));
  const Eigen::Vector2d swing_to = to.elevation_rad * Eigen::Vector2d(std::cos(to.plane_rad), std::sin(to.plane_rad));
  return std::max({(swing_to - swing_from).norm(), std::abs(to.axial_rad - from.axial_rad),
                   std::abs(to.elbow_rad - from.elbow_rad)});
}

double moveDuration_s(const JointPose& from, const JointPose& to, const PersonParams& params) {
  return params.move_base_s + poseDistance_rad(from, to) / params.move_rate_rad_s;
}

std::vector<JointPose> turnEveryWayPoses() {
  // Humerus forward-low, sideways, forward-up, behind, across the chest, overhead, then the
  // diagonals, each with the arm twisted the other way (±80°): the twist turns the field about
  // the humerus, the humerus's direction turns it across, together most of the sphere.
  return {poseDeg(90, 40, 80, 20),  poseDeg(0, 90, -80, 20),   poseDeg(90, 160, 80, 20),  poseDeg(-60, 50, -80, 20),
          poseDeg(150, 60, 80, 20), poseDeg(0, 170, -80, 20),  poseDeg(45, 110, 80, 20),  poseDeg(-30, 20, -80, 20),
          poseDeg(120, 100, -40, 20), poseDeg(30, 60, 40, 20)};
}

std::vector<ViaPose> cueViaPoses(PersonCue cue, const JointPose& from, double t0_s, const PersonParams& params) {
  std::vector<ViaPose> via{{t0_s, from}};
  const auto moveTo = [&via, &params](const JointPose& to) {
    via.push_back({via.back().t_s + moveDuration_s(via.back().pose, to, params), to});
  };
  switch (cue) {
    case PersonCue::kHoldStill: break;
    case PersonCue::kElbowExtended: moveTo(poseDeg(kRelaxedPlaneDeg, kRelaxedElevationDeg, 0.0, 0.0)); break;
    case PersonCue::kElbowFlexed:
      moveTo(poseDeg(kRelaxedPlaneDeg, kRelaxedElevationDeg, 0.0, params.flexed_elbow_deg));
      break;
    case PersonCue::kFreeMotion:
    case PersonCue::kTPose: moveTo(poseDeg(0.0, 90.0, 0.0, params.tpose_elbow_deg)); break;
    case PersonCue::kTurnEveryWay: {
      const std::vector<JointPose> turns = turnEveryWayPoses();
      moveTo(turns.front());
      for (int cycle = 0; cycle < params.turn_cycles; ++cycle) {
        for (std::size_t i = cycle == 0 ? 1 : 0; i < turns.size(); ++i) {
          via.push_back({via.back().t_s + params.turn_hold_s, via.back().pose});
          const double turn_s = std::max(params.turn_min_s, poseDistance_rad(via.back().pose, turns[i]) / params.turn_rate_rad_s);
          via.push_back({via.back().t_s + turn_s, turns[i]});
        }
      }
      break;
    }
  }
  return via;
}

PersonCue cueForWizard(const calibration::CalibrationWizard& wizard) {
  using calibration::StepPhase;
  using calibration::WizardStep;
  const StepPhase phase = wizard.phase();
  const bool instructed = phase == StepPhase::kWaiting || phase == StepPhase::kCollecting;
  switch (wizard.step()) {
    case WizardStep::kPotentiometer:
      if (!instructed) return PersonCue::kHoldStill;
      return wizard.potAtFlexedPoint() ? PersonCue::kElbowFlexed : PersonCue::kElbowExtended;
    case WizardStep::kGyroBias: return PersonCue::kHoldStill;
    case WizardStep::kMagnetometer:
      return phase == StepPhase::kCollecting ? PersonCue::kTurnEveryWay : PersonCue::kHoldStill;
    case WizardStep::kTPose: return instructed ? PersonCue::kTPose : PersonCue::kHoldStill;
    case WizardStep::kArm:
    case WizardStep::kSegments:
    case WizardStep::kDone: break;
  }
  return PersonCue::kFreeMotion;
}

}  // namespace armtracker::sim
