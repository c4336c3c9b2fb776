// The calibration wizard's state machine, driven with synthetic samples of known truth.
#include <doctest/doctest.h>

#include <cmath>

#include "armtracker/calibration/wizard.hpp"
#include "support/synthetic_imu.hpp"

namespace armtracker {
namespace {

using calibration::CalibrationWizard;
using calibration::StepPhase;
using calibration::WizardStep;

constexpr double kRadPerCount = 1.0 / 391.0;  // the simulated potentiometer's nominal slope
constexpr double kOffsetCounts = 300.0;

test::SyntheticStream stillStream(double duration_s, unsigned seed, Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero()) {
  test::SyntheticParams p;
  p.duration_s = duration_s;
  p.gyro_noise_rad_s = 0.001;  // ~0.06 °/s: a MEMS gyro at rest (gyro_bias.hpp)
  p.accel_noise_mps2 = 0.01;
  p.mag_noise_ut = 0.1;
  p.gyro_bias_rad_s = gyro_bias;
  p.seed = seed;
  return test::makeStream(p);
}

void feedAll(CalibrationWizard& wizard, const std::vector<ImuSample>& samples, double t_offset_s = 0.0,
             std::optional<double> pot = std::nullopt) {
  for (ImuSample s : samples) {
    s.t_s += t_offset_s;
    wizard.feed(s, pot);
  }
}

calibration::CalibrationProfile profileWithPot() {
  calibration::CalibrationProfile profile;
  profile.potentiometer = calibration::PotentiometerCalibration{kOffsetCounts, kRadPerCount};
  return profile;
}

}  // namespace

TEST_CASE("wizard: steps run in order, back and skip keep the profile") {
  CalibrationWizard wizard;
  CHECK(wizard.step() == WizardStep::kArm);
  wizard.setSide(ArmSide::kLeft);
  CHECK(wizard.phase() == StepPhase::kPassed);
  CHECK(wizard.profile().geometry.side == ArmSide::kLeft);
  wizard.next();
  CHECK(wizard.step() == WizardStep::kSegments);
  CHECK(wizard.phase() == StepPhase::kWaiting);
  wizard.back();
  CHECK(wizard.step() == WizardStep::kArm);
  CHECK(wizard.profile().geometry.side == ArmSide::kLeft);
  for (int i = 0; i < 10; ++i) wizard.next();
  CHECK(wizard.step() == WizardStep::kDone);
}

TEST_CASE("wizard: each step's outcome is kept, Done is complete only when every sensor step passed") {
  CalibrationWizard wizard;
  wizard.setSide(ArmSide::kLeft);
  CHECK(wizard.outcome(WizardStep::kArm) == calibration::StepOutcome::kPassed);
  wizard.next();  // to the segment lengths
  wizard.next();  // left without setting them: skipped, the defaults stand
  CHECK(wizard.outcome(WizardStep::kSegments) == calibration::StepOutcome::kSkipped);
  wizard.next();  // the potentiometer: skipped
  REQUIRE(wizard.step() == WizardStep::kGyroBias);
  wizard.begin();
  const auto moving = [] {
    test::SyntheticParams p;
    p.duration_s = 200.0;
    p.rate_sensor_rad_s = [](double t) { return Eigen::Vector3d(0.0, 0.0, 30.0 * kRadPerDeg * std::sin(2.0 * kPi * t)); };
    p.seed = 9;
    return test::makeStream(p);
  }();
  feedAll(wizard, moving.samples);  // never still: fails after its repeats
  CHECK(wizard.phase() == StepPhase::kFailed);
  CHECK(wizard.outcome(WizardStep::kGyroBias) == calibration::StepOutcome::kFailed);
  wizard.next();  // a failed step stays failed when left
  CHECK(wizard.outcome(WizardStep::kGyroBias) == calibration::StepOutcome::kFailed);
  wizard.next();  // the magnetometer: skipped
  wizard.next();  // the T-pose: skipped
  REQUIRE(wizard.step() == WizardStep::kDone);
  CHECK_FALSE(wizard.complete());
  CHECK(wizard.message() ==
        "Calibration not complete: Elbow potentiometer skipped, Gyro bias failed, Magnetometer skipped, T-pose skipped. "
        "Go back to those steps; a profile saved now keeps its earlier or default values for them.");
  CHECK(wizard.message().find("Calibration complete") == std::string::npos);
}

TEST_CASE("wizard: segment lengths from height are 0.186 H and 0.146 H, measured ones are checked") {
  CalibrationWizard wizard;
  wizard.goTo(WizardStep::kSegments);
  wizard.setSegmentsFromHeight(1.80);
  CHECK(wizard.phase() == StepPhase::kPassed);
  CHECK(wizard.profile().geometry.upper_arm_length_m == doctest::Approx(0.186 * 1.80).epsilon(1e-12));
  CHECK(wizard.profile().geometry.forearm_length_m == doctest::Approx(0.146 * 1.80).epsilon(1e-12));
  REQUIRE(wizard.profile().height_m.has_value());

  wizard.goTo(WizardStep::kSegments);
  wizard.setSegmentsFromHeight(3.2);
  CHECK(wizard.phase() == StepPhase::kFailed);
  CHECK(wizard.message().find("height") != std::string::npos);

  wizard.goTo(WizardStep::kSegments);
  wizard.setMeasuredSegments(0.31, 0.27);
  CHECK(wizard.phase() == StepPhase::kPassed);
  CHECK(wizard.profile().geometry.forearm_length_m == 0.27);
  CHECK_FALSE(wizard.profile().height_m.has_value());
  wizard.goTo(WizardStep::kSegments);
  wizard.setMeasuredSegments(-0.1, 0.27);
  CHECK(wizard.phase() == StepPhase::kFailed);
  CHECK(wizard.message().find("upper_arm_length_m") != std::string::npos);
}

TEST_CASE("wizard: the potentiometer's two points map to 0 and 90 degrees") {
  CalibrationWizard wizard;
  wizard.goTo(WizardStep::kPotentiometer);
  const auto still = stillStream(1.2, 3);
  const double flexed_counts = kOffsetCounts + (kPi / 2.0) / kRadPerCount;
  wizard.begin();
  feedAll(wizard, still.samples, 0.0, kOffsetCounts);
  CHECK(wizard.phase() == StepPhase::kWaiting);
  CHECK(wizard.potAtFlexedPoint());
  wizard.begin();
  feedAll(wizard, still.samples, 10.0, flexed_counts);
  INFO(wizard.message());
  REQUIRE(wizard.phase() == StepPhase::kPassed);
  const auto& cal = *wizard.profile().potentiometer;
  CHECK(calibration::elbowAngle_rad(cal, kOffsetCounts) == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(calibration::elbowAngle_rad(cal, flexed_counts) == doctest::Approx(kPi / 2.0).epsilon(1e-12));

  SUBCASE("an elbow at 50 deg, not 90, is refused by the pot's nominal scale and says what it read") {
    wizard.goTo(WizardStep::kPotentiometer);
    wizard.begin();
    feedAll(wizard, still.samples, 20.0, kOffsetCounts);
    wizard.begin();
    feedAll(wizard, still.samples, 30.0, kOffsetCounts + (50.0 * kPi / 180.0) / kRadPerCount);
    CHECK(wizard.phase() == StepPhase::kFailed);
    CHECK(wizard.outcome(WizardStep::kPotentiometer) == calibration::StepOutcome::kFailed);
    CHECK(wizard.message().find("about 50 deg") != std::string::npos);
    CHECK(wizard.message().find("not 90 deg") != std::string::npos);
  }
  SUBCASE("two readings too close fail and say so") {
    wizard.goTo(WizardStep::kPotentiometer);
    wizard.begin();
    feedAll(wizard, still.samples, 20.0, kOffsetCounts);
    wizard.begin();
    feedAll(wizard, still.samples, 30.0, kOffsetCounts + 10.0);
    CHECK(wizard.phase() == StepPhase::kFailed);
    CHECK(wizard.message().find("flex the elbow further") != std::string::npos);
  }
}

TEST_CASE("wizard: the gyro bias step repeats when the arm moves, then measures the bias") {
  const Eigen::Vector3d bias(0.01, -0.02, 0.005);  // rad/s, ~0.6 °/s: a MEMS turn-on bias
  CalibrationWizard wizard;
  wizard.goTo(WizardStep::kGyroBias);
  wizard.begin();
  feedAll(wizard, stillStream(1.0, 5, bias).samples, 0.0);
  CHECK(wizard.phase() == StepPhase::kCollecting);
  CHECK(wizard.repeats() == 0);
  // A turn at 30 °/s for 0.6 s inside the window.
  test::SyntheticParams moving;
  moving.duration_s = 0.6;
  moving.gyro_bias_rad_s = bias;
  moving.rate_sensor_rad_s = [](double) { return Eigen::Vector3d(0.0, 0.0, 30.0 * kRadPerDeg); };
  feedAll(wizard, test::makeStream(moving).samples, 1.0);
  CHECK(wizard.phase() == StepPhase::kCollecting);
  CHECK(wizard.repeats() >= 1);
  CHECK(wizard.message().find("motion detected") != std::string::npos);
  const double progress_after_motion = wizard.progress();
  CHECK(progress_after_motion < 0.2);
  // The window restarts at the first check that still sees the turn, up to 0.5 s after it
  // ended: 4 s of rest give the 3 s window room.
  feedAll(wizard, stillStream(4.0, 6, bias).samples, 2.0);
  INFO(wizard.message());
  REQUIRE(wizard.phase() == StepPhase::kPassed);
  // Std error of a 300-sample mean of 0.001 rad/s noise is 6e-5; 3e-4 is 5σ.
  CHECK((*wizard.profile().gyro_bias_sensor_rad_s - bias).norm() < 3e-4);
}

TEST_CASE("wizard: the T-pose captures q_u0 = identity and theta0 when still") {
  CalibrationWizard wizard({}, profileWithPot());
  wizard.goTo(WizardStep::kTPose);
  wizard.begin();
  const double theta0_rad = 5.0 * kRadPerDeg;
  feedAll(wizard, stillStream(3.2, 7).samples, 0.0, kOffsetCounts + theta0_rad / kRadPerCount);
  INFO(wizard.message());
  REQUIRE(wizard.phase() == StepPhase::kPassed);
  const auto& tpose = *wizard.profile().tpose;
  CHECK(tpose.elbow_angle0_rad == doctest::Approx(theta0_rad).epsilon(1e-9));
  CHECK(tpose.q_g_from_sensor0.angularDistance(Eigen::Quaterniond::Identity()) == 0.0);
  // g0 is the mean specific force at rest: +g up in the (level) sensor frame.
  CHECK((tpose.accel_g_mps2 - Eigen::Vector3d(0, 0, kStandardGravityMps2)).norm() < 0.01);

  SUBCASE("without a potentiometer calibration theta0 cannot be measured") {
    CalibrationWizard bare;
    bare.goTo(WizardStep::kTPose);
    bare.begin();
    feedAll(bare, stillStream(3.2, 7).samples, 0.0, kOffsetCounts);
    CHECK(bare.phase() == StepPhase::kFailed);
    CHECK(bare.message().find("potentiometer") != std::string::npos);
  }
}

namespace {

// A sensor tumbling about a slowly changing axis: its field direction sweeps the sphere.
test::SyntheticStream tumble(double duration_s) {
  test::SyntheticParams p;
  p.duration_s = duration_s;
  p.mag_noise_ut = 0.2;
  p.rate_sensor_rad_s = [](double t) {
    return Eigen::Vector3d(0.4 + 1.3 * std::sin(0.23 * t), 1.1 * std::cos(0.37 * t), 0.9 * std::sin(0.61 * t + 1.0));
  };
  return test::makeStream(p);
}

}  // namespace

TEST_CASE("wizard: the magnetometer passes with coverage and a small residual, and finds the hard iron") {
  const Eigen::Vector3d hard_iron_ut(12.0, -7.0, 4.0);
  CalibrationWizard wizard;
  wizard.goTo(WizardStep::kMagnetometer);
  wizard.begin();
  for (ImuSample s : tumble(40.0).samples) {
    s.mag_sensor_ut += hard_iron_ut;
    wizard.feed(s, std::nullopt);
    if (wizard.phase() != StepPhase::kCollecting) break;
  }
  INFO(wizard.message());
  REQUIRE(wizard.phase() == StepPhase::kPassed);
  REQUIRE(wizard.magFit().has_value());
  CHECK(wizard.magFit()->coverage_fraction >= 0.6);
  CHECK(wizard.magFit()->rms_residual_ut < 0.05 * 50.0);
  // 0.2 µT noise over hundreds of readings: the centre to well under 1 µT.
  CHECK((wizard.profile().magnetometer->hard_iron_ut - hard_iron_ut).norm() < 0.5);
}

TEST_CASE("wizard: the magnetometer fails on poor coverage and on a changing field, saying which") {
  calibration::WizardParams params;
  params.mag_max_s = 15.0;
  SUBCASE("a turn about one axis covers one great circle") {
    CalibrationWizard wizard(params);
    wizard.goTo(WizardStep::kMagnetometer);
    wizard.begin();
    test::SyntheticParams p;
    p.duration_s = 16.0;
    p.mag_noise_ut = 0.2;
    p.rate_sensor_rad_s = [](double) { return Eigen::Vector3d(0.0, 0.0, 1.0); };
    feedAll(wizard, test::makeStream(p).samples);
    INFO(wizard.message());
    CHECK(wizard.phase() == StepPhase::kFailed);
    CHECK(wizard.message().find("Too few directions covered") != std::string::npos);
  }
  SUBCASE("a field that changes by 40 % every 2 s leaves a large residual") {
    CalibrationWizard wizard(params);
    wizard.goTo(WizardStep::kMagnetometer);
    wizard.begin();
    for (ImuSample s : tumble(16.0).samples) {
      if (static_cast<int>(s.t_s / 2.0) % 2 == 1) s.mag_sensor_ut *= 1.4;
      wizard.feed(s, std::nullopt);
    }
    INFO(wizard.message());
    CHECK(wizard.phase() == StepPhase::kFailed);
    CHECK(wizard.message().find("residual") != std::string::npos);
  }
}

TEST_CASE("wizard: every step passed, in order: Done says complete") {
  CalibrationWizard wizard;
  wizard.setSide(ArmSide::kRight);
  wizard.next();
  wizard.setSegmentsFromHeight(1.75);
  wizard.next();
  const auto still = stillStream(3.2, 3);
  wizard.begin();
  feedAll(wizard, still.samples, 0.0, kOffsetCounts);
  wizard.begin();
  feedAll(wizard, still.samples, 10.0, kOffsetCounts + (kPi / 2.0) / kRadPerCount);
  REQUIRE(wizard.outcome(WizardStep::kPotentiometer) == calibration::StepOutcome::kPassed);
  wizard.next();
  wizard.begin();
  feedAll(wizard, still.samples, 20.0);
  REQUIRE(wizard.outcome(WizardStep::kGyroBias) == calibration::StepOutcome::kPassed);
  wizard.next();
  wizard.begin();
  for (ImuSample s : tumble(40.0).samples) {
    s.t_s += 30.0;
    wizard.feed(s, std::nullopt);
    if (wizard.phase() != StepPhase::kCollecting) break;
  }
  REQUIRE(wizard.outcome(WizardStep::kMagnetometer) == calibration::StepOutcome::kPassed);
  wizard.next();
  wizard.begin();
  feedAll(wizard, still.samples, 100.0, kOffsetCounts);
  INFO(wizard.message());
  REQUIRE(wizard.outcome(WizardStep::kTPose) == calibration::StepOutcome::kPassed);
  wizard.next();
  CHECK(wizard.step() == WizardStep::kDone);
  CHECK(wizard.complete());
  CHECK(wizard.message() == "Calibration complete: save the profile.");
}

}  // namespace armtracker
