#include "armtracker/calibration/wizard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace armtracker::calibration {

namespace {

const char* sensorName(MotionSensor sensor) {
  switch (sensor) {
    case MotionSensor::kGyro: return "gyro";
    case MotionSensor::kAccel: return "accelerometer";
    case MotionSensor::kMag: return "magnetometer";
    case MotionSensor::kNone: break;
  }
  return "sensor";
}

// "motion detected (gyro y std 1.20 > 0.60 °/s)": the test that failed, in the UI's units.
std::string motionText(const MotionFinding& m) {
  const bool gyro = m.sensor == MotionSensor::kGyro;
  const double k = gyro ? kDegPerRad : 1.0;
  char text[160];
  std::snprintf(text, sizeof text, "motion detected (%s %c %s %.2f > %.2f %s)", sensorName(m.sensor),
                m.axis >= 0 ? "xyz"[m.axis] : '?', m.measure == MotionMeasure::kStd ? "std" : "deviation", m.measured * k,
                m.limit * k, gyro ? "deg/s" : (m.sensor == MotionSensor::kAccel ? "m/s^2" : "uT"));
  return text;
}

// The steps that measure the sensors: a calibration is complete when all of them passed.
constexpr std::array<WizardStep, 4> kSensorSteps = {WizardStep::kPotentiometer, WizardStep::kGyroBias,
                                                    WizardStep::kMagnetometer, WizardStep::kTPose};

// A step's instruction with its one figure (a duration, a coverage) filled in.
std::string withNumber(const char* format, double value) {
  char text[200];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

void requirePositive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("WizardParams.") + name + " = " + std::to_string(value) + ", expected > 0");
  }
}

}  // namespace

const char* wizardStepName(WizardStep step) {
  switch (step) {
    case WizardStep::kArm: return "Arm";
    case WizardStep::kSegments: return "Segment lengths";
    case WizardStep::kPotentiometer: return "Elbow potentiometer";
    case WizardStep::kGyroBias: return "Gyro bias";
    case WizardStep::kMagnetometer: return "Magnetometer";
    case WizardStep::kTPose: return "T-pose";
    case WizardStep::kDone: return "Done";
  }
  return "?";
}

const char* stepPhaseName(StepPhase phase) {
  switch (phase) {
    case StepPhase::kWaiting: return "waiting";
    case StepPhase::kCollecting: return "collecting";
    case StepPhase::kPassed: return "passed";
    case StepPhase::kFailed: return "failed";
  }
  return "?";
}

const char* stepOutcomeName(StepOutcome outcome) {
  switch (outcome) {
    case StepOutcome::kNotDone: return "not done";
    case StepOutcome::kPassed: return "ok";
    case StepOutcome::kFailed: return "failed";
    case StepOutcome::kSkipped: return "skipped";
  }
  return "?";
}

void WizardParams::validate() const {
  requirePositive("gyro_window_s", gyro_window_s);
  requirePositive("tpose_window_s", tpose_window_s);
  requirePositive("pot_window_s", pot_window_s);
  requirePositive("mag_max_s", mag_max_s);
  requirePositive("pot_nominal_counts_per_deg", pot_nominal_counts_per_deg);
  requirePositive("pot_flexed_tolerance_deg", pot_flexed_tolerance_deg);
  if (mag_max_samples < magnetometer.min_samples) {
    throw std::invalid_argument("WizardParams.mag_max_samples = " + std::to_string(mag_max_samples) +
                                ", expected >= magnetometer.min_samples (" + std::to_string(magnetometer.min_samples) + ")");
  }
  if (mag_fit_every < 1) throw std::invalid_argument("WizardParams.mag_fit_every = 0, expected >= 1");
  if (max_repeats < 0) throw std::invalid_argument("WizardParams.max_repeats = " + std::to_string(max_repeats) + ", expected >= 0");
}

CalibrationWizard::CalibrationWizard(WizardParams params, CalibrationProfile profile)
    : params_(std::move(params)), profile_(std::move(profile)) {
  params_.validate();
  enter(WizardStep::kArm);
}

void CalibrationWizard::enter(WizardStep step) {
  step_ = step;
  phase_ = StepPhase::kWaiting;
  progress_ = 0.0;
  repeats_ = 0;
  capture_t0_s_.reset();
  window_.clear();
  pot_window_.clear();
  elbow_window_rad_.clear();
  pot_extended_counts_.reset();
  mag_samples_.clear();
  mag_since_fit_ = 0;
  mag_fit_.reset();
  switch (step) {
    case WizardStep::kArm: message_ = "Which arm carries the IMU?"; break;
    case WizardStep::kSegments: message_ = "Enter the measured segment lengths, or your height to estimate them."; break;
    case WizardStep::kPotentiometer:
      message_ = withNumber("Straighten the elbow fully, press Begin and hold it for %.1f s.", params_.pot_window_s);
      break;
    case WizardStep::kGyroBias:
      message_ = withNumber("Rest the arm (or the sensor) completely still, press Begin and hold for %.1f s.",
                            params_.gyro_window_s);
      break;
    case WizardStep::kMagnetometer:
      message_ = withNumber("Press Begin, then turn the arm slowly through every direction until %.0f%% of them are covered.",
                            100.0 * params_.magnetometer.min_coverage_fraction);
      break;
    case WizardStep::kTPose:
      message_ = withNumber("Stand in the T-pose (arm out sideways, palm down), press Begin and hold it for %.1f s.",
                            params_.tpose_window_s);
      break;
    case WizardStep::kDone: message_ = doneMessage(); break;
  }
}

bool CalibrationWizard::complete() const {
  return std::all_of(kSensorSteps.begin(), kSensorSteps.end(), [this](WizardStep s) { return outcome(s) == StepOutcome::kPassed; });
}

std::string CalibrationWizard::doneMessage() const {
  if (complete()) return "Calibration complete: save the profile.";
  std::string missing;
  for (const WizardStep s : kSensorSteps) {
    if (outcome(s) == StepOutcome::kPassed) continue;
    if (!missing.empty()) missing += ", ";
    missing += std::string(wizardStepName(s)) + " " + stepOutcomeName(outcome(s));
  }
  return "Calibration not complete: " + missing +
         ". Go back to those steps; a profile saved now keeps its earlier or default values for them.";
}

void CalibrationWizard::pass(std::string message) {
  phase_ = StepPhase::kPassed;
  outcomes_[static_cast<std::size_t>(step_)] = StepOutcome::kPassed;
  progress_ = 1.0;
  message_ = std::move(message);
}

void CalibrationWizard::fail(std::string message) {
  phase_ = StepPhase::kFailed;
  outcomes_[static_cast<std::size_t>(step_)] = StepOutcome::kFailed;
  message_ = std::move(message);
}

void CalibrationWizard::restartCapture(std::string why) {
  if (++repeats_ > params_.max_repeats) {
    fail(why + "; gave up after " + std::to_string(params_.max_repeats) + " repeats");
    return;
  }
  capture_t0_s_.reset();
  window_.clear();
  pot_window_.clear();
  elbow_window_rad_.clear();
  progress_ = 0.0;
  message_ = why + ": hold still, repeating (" + std::to_string(repeats_) + ")";
}

void CalibrationWizard::setSide(ArmSide side) {
  if (step_ != WizardStep::kArm) return;
  profile_.geometry.side = side;
  pass(side == ArmSide::kRight ? "Right arm." : "Left arm.");
}

void CalibrationWizard::setMeasuredSegments(double upper_arm_m, double forearm_m) {
  if (step_ != WizardStep::kSegments) return;
  ArmGeometry geometry = profile_.geometry;
  geometry.upper_arm_length_m = upper_arm_m;
  geometry.forearm_length_m = forearm_m;
  try {
    geometry.validate();
  } catch (const std::invalid_argument& e) {
    fail(e.what());
    return;
  }
  profile_.geometry = geometry;
  profile_.height_m.reset();
  pass("Measured lengths stored.");
}

void CalibrationWizard::setSegmentsFromHeight(double height_m) {
  if (step_ != WizardStep::kSegments) return;
  try {
    profile_.geometry = segmentsFromHeight(height_m, profile_.geometry.side);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
    return;
  }
  profile_.height_m = height_m;
  char text[128];
  std::snprintf(text, sizeof text, "Estimated from height %.2f m: upper arm %.3f m, forearm %.3f m.", height_m,
                profile_.geometry.upper_arm_length_m, profile_.geometry.forearm_length_m);
  pass(text);
}

void CalibrationWizard::begin() {
  switch (step_) {
    case WizardStep::kPotentiometer:
    case WizardStep::kGyroBias:
    case WizardStep::kMagnetometer:
    case WizardStep::kTPose: break;
    default: return;  // no capture in this step
  }
  const bool keep_extended = step_ == WizardStep::kPotentiometer && phase_ == StepPhase::kWaiting;
  const std::optional<double> extended = keep_extended ? pot_extended_counts_ : std::nullopt;
  enter(step_);
  pot_extended_counts_ = extended;
  phase_ = StepPhase::kCollecting;
  const double window_s = step_ == WizardStep::kPotentiometer ? params_.pot_window_s
                          : step_ == WizardStep::kGyroBias    ? params_.gyro_window_s
                                                              : params_.tpose_window_s;
  message_ = step_ == WizardStep::kMagnetometer
                 ? withNumber("Turn the arm through every direction (at most %.0f s)...", params_.mag_max_s)
                 : withNumber("Hold still for %.1f s...", window_s);
}

void CalibrationWizard::next() {
  if (step_ == WizardStep::kDone) return;
  StepOutcome& current = outcomes_[static_cast<std::size_t>(step_)];
  if (current == StepOutcome::kNotDone) current = StepOutcome::kSkipped;
  enter(static_cast<WizardStep>(static_cast<int>(step_) + 1));
}

void CalibrationWizard::back() {
  if (step_ != WizardStep::kArm) enter(static_cast<WizardStep>(static_cast<int>(step_) - 1));
}

void CalibrationWizard::goTo(WizardStep step) { enter(step); }

ImuSample CalibrationWizard::corrected(const ImuSample& sample) const {
  ImuSample out = sample;
  if (profile_.gyro_bias_sensor_rad_s) out.gyro_sensor_rad_s -= *profile_.gyro_bias_sensor_rad_s;
  if (profile_.magnetometer) out.mag_sensor_ut = applyMagCalibration(*profile_.magnetometer, sample.mag_sensor_ut);
  return out;
}

void CalibrationWizard::feed(const ImuSample& sample, std::optional<double> pot_counts) {
  if (phase_ != StepPhase::kCollecting || !std::isfinite(sample.t_s)) return;
  if (!capture_t0_s_) capture_t0_s_ = sample.t_s;
  switch (step_) {
    case WizardStep::kPotentiometer: feedPotentiometer(sample, pot_counts); break;
    case WizardStep::kGyroBias: feedGyro(sample); break;
    case WizardStep::kMagnetometer: feedMagnetometer(sample); break;
    case WizardStep::kTPose: feedTPose(sample, pot_counts); break;
    default: break;
  }
}

void CalibrationWizard::feedPotentiometer(const ImuSample& sample, std::optional<double> pot_counts) {
  if (pot_counts && std::isfinite(*pot_counts)) pot_window_.push_back(*pot_counts);
  const double elapsed_s = sample.t_s - *capture_t0_s_;
  progress_ = std::clamp(elapsed_s / params_.pot_window_s, 0.0, 1.0);
  if (elapsed_s < params_.pot_window_s) return;
  if (pot_window_.size() < 2) {
    fail("No potentiometer readings arrived: check the elbow sensor's cable, then Begin again.");
    return;
  }
  double mean = 0.0;
  for (double c : pot_window_) mean += c / static_cast<double>(pot_window_.size());
  if (!pot_extended_counts_) {
    pot_extended_counts_ = mean;
    phase_ = StepPhase::kWaiting;
    progress_ = 0.0;
    char text[160];
    std::snprintf(text, sizeof text, "Extended: %.0f counts. Now flex the elbow to %.0f deg, press Begin and hold it for %.1f s.",
                  mean, params_.potentiometer.flexed_angle_deg, params_.pot_window_s);
    message_ = text;
    return;
  }
  const PotentiometerResult result = calibratePotentiometer(*pot_extended_counts_, mean, params_.potentiometer);
  const double extended = *pot_extended_counts_;
  pot_extended_counts_.reset();
  // The slope comes from the angle the person says the arm is at; the pot's nominal scale
  // checks that claim (a slope off by the angle's error would mis-scale every elbow angle).
  const double nominal_deg = std::abs(mean - extended) / params_.pot_nominal_counts_per_deg;
  if (result.status == PotentiometerStatus::kOk &&
      std::abs(nominal_deg - params_.potentiometer.flexed_angle_deg) > params_.pot_flexed_tolerance_deg) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "The elbow was at about %.0f deg by the potentiometer's nominal scale (%.1f counts/deg), not %.0f deg: "
                  "start again from full extension and flex to a right angle.",
                  nominal_deg, params_.pot_nominal_counts_per_deg, params_.potentiometer.flexed_angle_deg);
    fail(text);
    return;
  }
  switch (result.status) {
    case PotentiometerStatus::kOk: {
      profile_.potentiometer = result.calibration;
      char text[128];
      std::snprintf(text, sizeof text, "Potentiometer: %.0f counts at 0 deg, %.0f at %.0f deg.", extended, mean,
                    params_.potentiometer.flexed_angle_deg);
      pass(text);
      return;
    }
    case PotentiometerStatus::kSpanTooSmall:
      fail("The two readings differ by too little: flex the elbow further, then Begin again from full extension.");
      return;
    case PotentiometerStatus::kCountsOutOfRange: fail("A reading is outside the ADC's range: check the sensor."); return;
    case PotentiometerStatus::kInvalidParams: fail("Invalid potentiometer parameters."); return;
  }
}

void CalibrationWizard::feedGyro(const ImuSample& sample) {
  window_.push_back(sample);
  const double elapsed_s = sample.t_s - *capture_t0_s_;
  progress_ = std::clamp(elapsed_s / params_.gyro_window_s, 0.0, 1.0);
  // Motion is checked as the window fills (every ~0.5 s of it), so a person sees at once that
  // the capture restarted rather than after the whole window.
  const bool full = elapsed_s >= params_.gyro_window_s;
  if (!full && window_.size() % 50 != 0) return;
  const StillnessResult still = checkStillness(window_, params_.gyro_stillness);
  if (still.status == StillnessStatus::kMotionDetected) {
    restartCapture(motionText(still.motion));
    return;
  }
  if (!full) return;
  const GyroBiasResult result = estimateGyroBias(window_, params_.gyro_stillness);
  if (result.status == StillnessStatus::kOk) {
    profile_.gyro_bias_sensor_rad_s = result.bias_sensor_rad_s;
    const Eigen::Vector3d b = result.bias_sensor_rad_s * kDegPerRad;
    char text[128];
    std::snprintf(text, sizeof text, "Gyro bias (%.3f, %.3f, %.3f) deg/s from %zu samples.", b.x(), b.y(), b.z(),
                  result.used_samples);
    pass(text);
  } else if (result.status == StillnessStatus::kMotionDetected) {
    restartCapture(motionText(result.motion));
  } else {
    fail("Too few usable gyro samples: check the link, then Begin again.");
  }
}

void CalibrationWizard::feedMagnetometer(const ImuSample& sample) {
  const double elapsed_s = sample.t_s - *capture_t0_s_;
  if (sample.mag_sensor_ut.allFinite() && mag_samples_.size() < params_.mag_max_samples) {
    mag_samples_.push_back(sample.mag_sensor_ut);
    ++mag_since_fit_;
  }
  if (mag_since_fit_ >= params_.mag_fit_every && mag_samples_.size() >= params_.magnetometer.min_samples) {
    mag_since_fit_ = 0;
    mag_fit_ = calibrateMagnetometer(mag_samples_, params_.magnetometer);
    progress_ = std::clamp(mag_fit_->coverage_fraction / params_.magnetometer.min_coverage_fraction, 0.0, 1.0);
    if (mag_fit_->status == MagCalibrationStatus::kOk) {
      profile_.magnetometer = mag_fit_->calibration;
      char text[160];
      std::snprintf(text, sizeof text, "Magnetometer: hard iron |h| %.1f uT, field %.1f uT, residual %.2f uT, coverage %.0f%%.",
                    mag_fit_->calibration.hard_iron_ut.norm(), mag_fit_->calibration.field_norm_ut,
                    mag_fit_->rms_residual_ut, 100.0 * mag_fit_->coverage_fraction);
      pass(text);
      return;
    }
  }
  const bool out_of_room = mag_samples_.size() >= params_.mag_max_samples && mag_since_fit_ == 0;
  if (elapsed_s < params_.mag_max_s && !out_of_room) return;
  const MagCalibrationStatus status = mag_fit_ ? mag_fit_->status : MagCalibrationStatus::kTooFewSamples;
  switch (status) {
    case MagCalibrationStatus::kPoorCoverage: fail("Too few directions covered: turn the arm more ways, then Begin again."); break;
    case MagCalibrationStatus::kPoorFit:
      fail("The fit's residual is too large: the field changed (iron nearby?); move away from metal and Begin again.");
      break;
    case MagCalibrationStatus::kNotEllipsoid: fail("The readings are nearly planar: turn the arm about more axes."); break;
    default: fail("Too few magnetometer readings: check the link, then Begin again."); break;
  }
}

void CalibrationWizard::feedTPose(const ImuSample& sample, std::optional<double> pot_counts) {
  window_.push_back(corrected(sample));
  // θ0 from the calibrated potentiometer; without a calibration the T-pose cannot measure it.
  if (pot_counts && profile_.potentiometer) elbow_window_rad_.push_back(elbowAngle_rad(*profile_.potentiometer, *pot_counts));
  const double elapsed_s = sample.t_s - *capture_t0_s_;
  progress_ = std::clamp(elapsed_s / params_.tpose_window_s, 0.0, 1.0);
  const bool full = elapsed_s >= params_.tpose_window_s;
  if (!full && window_.size() % 50 != 0) return;
  const StillnessResult still = checkStillness(window_, params_.tpose.stillness);
  if (still.status == StillnessStatus::kMotionDetected) {
    restartCapture(motionText(still.motion));
    return;
  }
  if (!full) return;
  const TPoseResult result = estimateTPoseReference(window_, elbow_window_rad_, params_.tpose);
  switch (result.status) {
    case TPoseStatus::kOk: {
      CalibrationProfile::TPose tpose;
      tpose.q_g_from_sensor0 = result.reference.q_g_from_sensor0;
      tpose.elbow_angle0_rad = result.reference.elbow_angle0_rad;
      tpose.accel_g_mps2 = result.reference.accel_g_mps2;
      tpose.mag_g_ut = result.reference.mag_g_ut;
      profile_.tpose = tpose;
      char text[128];
      std::snprintf(text, sizeof text, "T-pose captured: q_u0 = identity, theta0 = %.1f deg.",
                    tpose.elbow_angle0_rad * kDegPerRad);
      pass(text);
      return;
    }
    case TPoseStatus::kMotionDetected: restartCapture(motionText(result.stillness.motion)); return;
    case TPoseStatus::kElbowMoving: restartCapture("elbow moving"); return;
    case TPoseStatus::kNoElbowAngle:
      fail(profile_.potentiometer ? "No elbow readings arrived: check the potentiometer."
                                  : "Calibrate the elbow potentiometer first (theta0 needs it).");
      return;
    case TPoseStatus::kNoMagnetometer: fail("No magnetometer readings: check the link."); return;
    default: fail("Too few usable samples: check the link, then Begin again."); return;
  }
}

}  // namespace armtracker::calibration
