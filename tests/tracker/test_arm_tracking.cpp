// Whole-arm tracking on simulated recordings: noise-free data tracks to the truth, and the
// realistic sensor model stays far inside the paper's errors.
#include <doctest/doctest.h>

#include <cstdio>

#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/arm_errors.hpp"

using namespace armtracker;

namespace {

ArmRecording record(const sim::MotionSpec& spec, const sim::SensorModelParams& sensors, const ArmGeometry& geometry) {
  return sim::toRecording(sim::simulate(sim::ArmTrajectory(spec), sensors, geometry, spec.duration_s, spec.seed));
}

}  // namespace

TEST_CASE("tracking: a noise-free recording tracks to under 1 mm") {
  sim::SensorModelParams ideal = sim::SensorModelParams::ideal();
  ArmGeometry geometry;
  ArmTrackingParams params;
  // Told that its gyro is perfect, the filter integrates it: what is left tests the frames,
  // the T-pose reference and eqs. (5)–(8) end to end. (With its default noise it would lean
  // on the accelerometer, which sees the arm's real linear acceleration even when ideal.)
  params.filters.robust.gyro_noise_rad_per_sqrt_s = 1e-7;
  params.filters.robust.gyro_rate_noise_gain = 0.0;
  params.filters.robust.bias_walk_rad_s_per_sqrt_s = 1e-9;
  params.filters.robust.initial_bias_std_rad_s = 1e-6;
  // The ideal potentiometer has the nominal calibration; without nonlinearity it is exact.
  for (const auto motion : {sim::Motion::kReachForward, sim::Motion::kHyperabductionAdduction, sim::Motion::kHandToMouth}) {
    sim::MotionSpec spec;
    spec.motion = motion;
    spec.speed = sim::Speed::kMedium;
    spec.duration_s = 15.0;
    spec.seed = 4;
    const auto recording = record(spec, ideal, geometry);
    const ArmErrors e = armErrors(trackRecording(recording, params), recording);
    INFO(sim::motionName(motion) << ": elbow " << e.elbow_rmse_m * 1000 << " mm, wrist " << e.wrist_rmse_m * 1000 << " mm");
    CHECK(e.elbow_rmse_m < 1e-3);
    CHECK(e.wrist_rmse_m < 1e-3);
  }
}

TEST_CASE("tracking: realistic sensors stay far inside the paper's 4 cm / 10 cm, the default better than 'paper'") {
  ArmGeometry geometry;
  double robust_elbow = 0.0, robust_wrist = 0.0, paper_elbow = 0.0;
  int trials = 0;
  for (const auto motion : {sim::Motion::kPickingUpObject, sim::Motion::kShoulderFlexion, sim::Motion::kGivingDirections}) {
    for (const auto speed : {sim::Speed::kSlow, sim::Speed::kRapid}) {
      sim::MotionSpec spec;
      spec.motion = motion;
      spec.speed = speed;
      spec.duration_s = 20.0;
      spec.seed = 9;
      const auto recording = record(spec, sim::SensorModelParams{}, geometry);
      ArmTrackingParams params;
      const ArmErrors robust = armErrors(trackRecording(recording, params), recording);
      params.filter_name = "paper";
      const ArmErrors paper = armErrors(trackRecording(recording, params), recording);
      robust_elbow += robust.elbow_rmse_m;
      robust_wrist += robust.wrist_rmse_m;
      paper_elbow += paper.elbow_rmse_m;
      ++trials;
    }
  }
  robust_elbow /= trials;
  robust_wrist /= trials;
  paper_elbow /= trials;
  std::printf("tracking, 6 simulated trials: robust elbow %.2f cm wrist %.2f cm; paper elbow %.2f cm\n",
              robust_elbow * 100, robust_wrist * 100, paper_elbow * 100);
  // Measured 0.29 / 0.72 cm on these six; bounds leave ~50 % headroom.
  CHECK(robust_elbow < 0.0045);
  CHECK(robust_wrist < 0.011);
  CHECK(robust_elbow < paper_elbow);
}

TEST_CASE("tracking: a recording without an elbow angle, and bad params, are refused") {
  ArmRecording recording;
  recording.samples.resize(10);
  CHECK_THROWS_WITH_AS(trackRecording(recording, ArmTrackingParams{}), doctest::Contains("neither elbow_deg nor pot_raw"),
                       std::invalid_argument);
  ArmTrackingParams bad;
  bad.geometry.forearm_length_m = -1.0;
  recording.elbow_rad.assign(10, 0.0);
  CHECK_THROWS_AS(trackRecording(recording, bad), std::invalid_argument);
}

TEST_CASE("tracking: the calibration profile's gyro bias and hard/soft iron are removed before the filter") {
  // A noise-free recording whose gyro reads a constant bias and whose magnetometer sees hard
  // and soft iron: told both corrections, the tracker sees the clean sensors again.
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kReachSideways;
  spec.duration_s = 12.0;
  spec.seed = 5;
  const ArmGeometry geometry;
  const auto clean = record(spec, sim::SensorModelParams::ideal(), geometry);
  calibration::MagCalibration mag;
  mag.hard_iron_ut = {12.0, -7.0, 20.0};
  mag.soft_iron_correction << 1.05, 0.02, 0.0, 0.02, 0.97, 0.01, 0.0, 0.01, 0.985;
  const Eigen::Vector3d bias_rad_s(0.02, -0.015, 0.01);
  ArmRecording distorted = clean;
  for (auto& s : distorted.samples) {
    s.gyro_sensor_rad_s += bias_rad_s;
    s.mag_sensor_ut = mag.soft_iron_correction.inverse() * s.mag_sensor_ut + mag.hard_iron_ut;  // raw = W⁻¹ calibrated + h
  }
  ArmTrackingParams corrected;
  corrected.gyro_bias_sensor_rad_s = bias_rad_s;
  corrected.magnetometer = mag;
  // The corrected samples equal the clean ones (to rounding) ...
  for (std::size_t i = 0; i < distorted.samples.size(); i += 97) {
    const ImuSample back = calibratedSample(distorted.samples[i], corrected);
    CHECK((back.gyro_sensor_rad_s - clean.samples[i].gyro_sensor_rad_s).norm() < 1e-12);
    CHECK((back.mag_sensor_ut - clean.samples[i].mag_sensor_ut).norm() < 1e-9);  // µT-sized values, double rounding
  }
  // ... so the tracks agree, and without the corrections the error is visibly larger.
  const ArmErrors e_clean = armErrors(trackRecording(clean, ArmTrackingParams{}), clean);
  const ArmErrors e_corrected = armErrors(trackRecording(distorted, corrected), distorted);
  const ArmErrors e_raw = armErrors(trackRecording(distorted, ArmTrackingParams{}), distorted);
  MESSAGE("orientation RMSE: clean " << e_clean.orientation_rmse_deg << " deg, corrected " << e_corrected.orientation_rmse_deg
                                     << " deg, uncorrected " << e_raw.orientation_rmse_deg << " deg");
  CHECK(std::abs(e_corrected.orientation_rmse_deg - e_clean.orientation_rmse_deg) < 0.05);
  CHECK(e_raw.orientation_rmse_deg > e_corrected.orientation_rmse_deg + 0.2);
}
