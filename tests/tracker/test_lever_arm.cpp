// The lever-arm alignment (calibration/lever_arm.hpp): the fit finds the case's turn about
// the hinge from brisk motion, keeps its hands off when the motion is too slow to show it,
// refuses what is not a rotation about a fixed shoulder, and improves the tracked elbow.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/arm_errors.hpp"

using namespace armtracker;

namespace {

sim::MotionSpec spec(sim::Motion motion, sim::Speed speed, unsigned seed) {
  sim::MotionSpec s;
  s.motion = motion;
  s.speed = speed;
  s.duration_s = 20.0;
  s.seed = seed;
  return s;
}

ArmRecording record(const sim::MotionSpec& s, const sim::SensorModelParams& sensors, const ArmGeometry& geometry) {
  return sim::toRecording(sim::simulate(sim::ArmTrajectory(s), sensors, geometry, s.duration_s, s.seed));
}

// Ideal sensors, the case turned by yaw_deg about the bone's z (the hinge): the part of the
// mounting the T-pose cannot see. mounting_error_deg is the angle, the axis is drawn per
// seed, so the yaw is set on the recording instead: the IMU frame is rotated after the fact.
ArmRecording yawedRecording(const sim::MotionSpec& s, double yaw_deg, sim::SensorModelParams sensors,
                                const ArmGeometry& geometry) {
  sensors.mounting_error_deg = 0.0;
  ArmRecording rec = record(s, sensors, geometry);
  // q_upperarm_from_imu = Rz(yaw): a vector v_upperarm reads Rz(yaw)⁻¹ v in the IMU frame.
  const Eigen::Quaterniond q_imu_from_upperarm(Eigen::AngleAxisd(-yaw_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()));
  for (ImuSample& sample : rec.samples) {
    sample.gyro_sensor_rad_s = q_imu_from_upperarm * sample.gyro_sensor_rad_s;
    sample.accel_sensor_mps2 = q_imu_from_upperarm * sample.accel_sensor_mps2;
    sample.mag_sensor_ut = q_imu_from_upperarm * sample.mag_sensor_ut;
  }
  return rec;
}

}  // namespace

TEST_CASE("lever arm: brisk motion recovers the case's yaw about the hinge, either arm, on or off the bone axis") {
  sim::SensorModelParams sensors = sim::SensorModelParams::ideal();
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    for (const double radial_m : {0.0, 0.06}) {
      for (const double yaw_deg : {-2.5, 1.5}) {
        CAPTURE(side == ArmSide::kRight);
        CAPTURE(radial_m);
        CAPTURE(yaw_deg);
        ArmGeometry geometry;
        geometry.side = side;
        sensors.imu_radial_offset_m = radial_m;
        const ArmRecording rec =
            yawedRecording(spec(sim::Motion::kShoulderFlexion, sim::Speed::kRapid, 3), yaw_deg, sensors, geometry);
        ArmTrackingParams params;
        params.geometry = geometry;
        const ArmTrack track = trackRecording(rec, params);
        REQUIRE(track.lever_arm);
        const calibration::LeverArmFit& fit = *track.lever_arm;
        REQUIRE(fit.valid);
        // Seen from the IMU the bone axis is Rz(yaw)⁻¹ x, at −yaw: that is the fit's yaw.
        // Ideal sensors: within 0.2°; the filter's own tilt error leaking gravity is what is
        // left.
        CHECK(std::abs(fit.yaw_fit_rad * kDegPerRad + yaw_deg) < 0.2);
        // A sharp fit (its standard error is the systematic floor, ~0.6° here) is applied
        // nearly in full against the 3° prior.
        CHECK(fit.yaw_std_rad * kDegPerRad < 1.0);
        CHECK(std::abs(fit.yaw_applied_rad - fit.yaw_fit_rad) < 0.1 * std::abs(fit.yaw_fit_rad));
        // The lever: 0.6 l_u along the bone, radial_m out along z_IMU, within 5 mm.
        const double sign = side == ArmSide::kRight ? 1.0 : -1.0;
        const Eigen::Vector3d lever_upperarm(sign * 0.6 * geometry.upper_arm_length_m, 0.0, radial_m);
        const Eigen::Vector3d lever_imu =
            Eigen::AngleAxisd(-yaw_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()) * lever_upperarm;
        CHECK((fit.lever_sensor_m - lever_imu).norm() < 5e-3);
      }
    }
  }
}

TEST_CASE("lever arm: the alignment brings the elbow closer to the truth on brisk motion, and never far worse on slow") {
  // Realistic sensors but for the mounting, which is a pure 2° yaw about the hinge here.
  const ArmGeometry geometry;
  for (const auto motion : {sim::Motion::kReachUp, sim::Motion::kHyperflexionExtension}) {
    CAPTURE(sim::motionName(motion));
    sim::SensorModelParams sensors;
    const ArmRecording brisk = yawedRecording(spec(motion, sim::Speed::kRapid, 5), 2.0, sensors, geometry);
    const ArmRecording slow = yawedRecording(spec(motion, sim::Speed::kSlow, 5), 2.0, sensors, geometry);
    ArmTrackingParams on, off;
    off.lever_arm_alignment = false;
    const double brisk_on = armErrors(trackRecording(brisk, on), brisk).elbow_rmse_m;
    const double brisk_off = armErrors(trackRecording(brisk, off), brisk).elbow_rmse_m;
    const double slow_on = armErrors(trackRecording(slow, on), slow).elbow_rmse_m;
    const double slow_off = armErrors(trackRecording(slow, off), slow).elbow_rmse_m;
    INFO("brisk " << brisk_off * 100 << " -> " << brisk_on * 100 << " cm, slow " << slow_off * 100 << " -> "
                  << slow_on * 100 << " cm");
    CHECK(brisk_on < 0.6 * brisk_off);
    // Slow motion shows the yaw poorly; the posterior keeps the change small either way.
    CHECK(slow_on < slow_off + 0.1e-2);
  }
}

TEST_CASE("lever arm: a slow, weak fit is shrunk toward the T-pose's alignment") {
  const ArmGeometry geometry;
  const ArmRecording rec =
      yawedRecording(spec(sim::Motion::kFullElbowFlexion, sim::Speed::kSlow, 2), 2.0, sim::SensorModelParams{}, geometry);
  const ArmTrack track = trackRecording(rec, ArmTrackingParams{});
  REQUIRE(track.lever_arm);
  const calibration::LeverArmFit& fit = *track.lever_arm;
  REQUIRE(fit.valid);
  // An elbow exercise hardly moves the upper arm: little signal, a large standard error, and
  // so almost none of the (unreliable) fitted yaw is applied.
  CHECK(fit.yaw_std_rad > 3.0 * kRadPerDeg);
  CHECK(std::abs(fit.yaw_applied_rad) < 0.3 * std::abs(fit.yaw_fit_rad) + 1e-12);
}

TEST_CASE("lever arm: what is not a rotation about a fixed shoulder is refused, and the T-pose alignment kept") {
  const ArmGeometry geometry;
  SUBCASE("an IMU at the shoulder joint itself: no lever along the bone") {
    sim::SensorModelParams sensors = sim::SensorModelParams::ideal();
    sensors.imu_lever_fraction = 0.0;
    sensors.imu_radial_offset_m = 0.0;
    const ArmRecording rec = record(spec(sim::Motion::kReachForward, sim::Speed::kRapid, 1), sensors, geometry);
    ArmTrackingParams on, off;
    off.lever_arm_alignment = false;
    const ArmTrack track = trackRecording(rec, on);
    REQUIRE(track.lever_arm);
    CHECK_FALSE(track.lever_arm->valid);
    CHECK(track.lever_arm->refusal.find("outside") != std::string::npos);
    // Refused: the output is the T-pose alignment's, sample for sample.
    const ArmTrack plain = trackRecording(rec, off);
    for (std::size_t i = 0; i < track.t_s.size(); i += 97) {
      CHECK(track.q_G_from_upperarm[i].isApprox(plain.q_G_from_upperarm[i], 1e-12));
    }
  }
  SUBCASE("a sharp fit beyond max_yaw_rad (8°): the lever is not where the model puts it") {
    const ArmRecording rec =
        yawedRecording(spec(sim::Motion::kShoulderFlexion, sim::Speed::kRapid, 3), 15.0, sim::SensorModelParams::ideal(), geometry);
    const ArmTrack track = trackRecording(rec, ArmTrackingParams{});
    REQUIRE(track.lever_arm);
    CHECK_FALSE(track.lever_arm->valid);
    CHECK(track.lever_arm->refusal.find("not on the hinge's line") != std::string::npos);
    // Raised past the turn, the same fit is accepted and finds it.
    ArmTrackingParams wide;
    wide.lever_arm.max_yaw_rad = 20.0 * kRadPerDeg;
    const ArmTrack accepted = trackRecording(rec, wide);
    REQUIRE(accepted.lever_arm->valid);
    CHECK(std::abs(accepted.lever_arm->yaw_fit_rad * kDegPerRad + 15.0) < 0.3);
  }
  SUBCASE("a recording that is all T-pose: nothing after it to fit") {
    sim::MotionSpec s = spec(sim::Motion::kReachForward, sim::Speed::kRapid, 1);
    s.duration_s = 2.8;  // inside the 3 s still T-pose, past its 2 s window
    const ArmRecording rec = record(s, sim::SensorModelParams{}, geometry);
    const ArmTrack track = trackRecording(rec, ArmTrackingParams{});
    // Shorter than the window, it has no T-pose to define G at all.
    s.duration_s = 1.5;
    CHECK_THROWS_AS(trackRecording(record(s, sim::SensorModelParams{}, geometry), ArmTrackingParams{}), NoTPoseError);
    REQUIRE(track.lever_arm);
    CHECK_FALSE(track.lever_arm->valid);
    CHECK_FALSE(track.lever_arm->refusal.empty());
  }
  SUBCASE("--init accmag has no T-pose frame to turn: no fit is made") {
    const ArmRecording rec = record(spec(sim::Motion::kReachForward, sim::Speed::kRapid, 1), sim::SensorModelParams{}, geometry);
    ArmTrackingParams params;
    params.init = InitMode::kAccMag;
    CHECK_FALSE(trackRecording(rec, params).lever_arm.has_value());
  }
}

TEST_CASE("lever arm: non-finite readings and gaps are skipped, not fitted") {
  const ArmGeometry geometry;
  sim::SensorModelParams sensors = sim::SensorModelParams::ideal();
  ArmRecording rec = yawedRecording(spec(sim::Motion::kReachUp, sim::Speed::kRapid, 7), 1.5, sensors, geometry);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 400; i < rec.samples.size(); i += 53) rec.samples[i].accel_sensor_mps2.x() = nan;
  for (std::size_t i = 450; i < rec.samples.size(); i += 71) rec.samples[i].gyro_sensor_rad_s.y() = nan;
  const ArmTrack track = trackRecording(rec, ArmTrackingParams{});
  REQUIRE(track.lever_arm);
  REQUIRE(track.lever_arm->valid);
  CHECK(track.lever_arm->lever_sensor_m.allFinite());
  CHECK(std::abs(track.lever_arm->yaw_fit_rad * kDegPerRad + 1.5) < 0.3);
}

TEST_CASE("lever arm: a calibrated gyro bias is removed once, not twice") {
  // The same recording with a constant added to every gyro reading, and that constant given as
  // the calibration profile's bias: the filter sees identical samples, and so must the fit.
  const ArmGeometry geometry;
  const ArmRecording rec =
      yawedRecording(spec(sim::Motion::kReachUp, sim::Speed::kRapid, 7), 1.5, sim::SensorModelParams{}, geometry);
  ArmRecording offset = rec;
  const Eigen::Vector3d bias_rad_s(0.02, -0.03, 0.01);
  for (ImuSample& sample : offset.samples) sample.gyro_sensor_rad_s += bias_rad_s;
  ArmTrackingParams calibrated;
  calibrated.gyro_bias_sensor_rad_s = bias_rad_s;
  const ArmTrack plain = trackRecording(rec, ArmTrackingParams{});
  const ArmTrack corrected = trackRecording(offset, calibrated);
  REQUIRE(plain.lever_arm->valid);
  REQUIRE(corrected.lever_arm->valid);
  // Only the rounding of adding and removing the constant may differ.
  CHECK(std::abs(corrected.lever_arm->yaw_fit_rad - plain.lever_arm->yaw_fit_rad) < 1e-9);
  CHECK((corrected.lever_arm->lever_sensor_m - plain.lever_arm->lever_sensor_m).norm() < 1e-9);
}

TEST_CASE("lever arm: parameters out of range are named") {
  calibration::LeverArmParams params;
  params.prior_yaw_std_rad = 0.0;
  CHECK_THROWS_WITH_AS(params.validate(), doctest::Contains("lever_arm.prior_yaw_std_rad"), std::invalid_argument);
  params = {};
  params.jackknife_blocks = 2;
  CHECK_THROWS_WITH_AS(params.validate(), doctest::Contains("lever_arm.jackknife_blocks = 2"), std::invalid_argument);
  params = {};
  params.max_lever_fraction = 0.1;  // below the minimum
  CHECK_THROWS_WITH_AS(params.validate(), doctest::Contains("lever_arm.max_lever_fraction"), std::invalid_argument);
}
