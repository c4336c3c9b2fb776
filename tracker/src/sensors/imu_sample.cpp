#include "armtracker/sensors/imu_sample.hpp"

#include <cmath>

namespace armtracker {

namespace {
bool usable(const Eigen::Vector3d& v, double saturation) {
  return v.allFinite() && v.cwiseAbs().maxCoeff() < saturation;
}
}  // namespace

SampleValidity checkSample(const ImuSample& sample, const SensorLimits& limits) {
  SampleValidity validity;
  validity.time_ok = std::isfinite(sample.t_s);
  validity.gyro_ok = usable(sample.gyro_sensor_rad_s, limits.gyro_saturation_rad_s);
  // An all-zero accelerometer or magnetometer is a dead sensor or an unfilled field.
  validity.accel_ok = usable(sample.accel_sensor_mps2, limits.accel_saturation_mps2) &&
                      sample.accel_sensor_mps2.squaredNorm() > 1e-6;
  validity.mag_ok = usable(sample.mag_sensor_ut, limits.mag_saturation_ut) &&
                    sample.mag_sensor_ut.squaredNorm() > 1e-6;
  return validity;
}

SampleClock::Step SampleClock::advance(double t_s) {
  Step step;
  if (!std::isfinite(t_s)) {
    step.stamp_ok = false;
    step.dt_s = has_previous_ ? period_estimate_s_ : 0.0;
    if (has_previous_) previous_t_s_ += step.dt_s;
    return step;
  }
  if (!has_previous_) {
    has_previous_ = true;
    previous_t_s_ = t_s;
    return step;
  }
  const double dt_s = t_s - previous_t_s_;
  if (!(dt_s > 0.0)) {
    // A repeated or slightly backwards stamp: assume one period passed, so the next good
    // stamp is not credited with it twice. A jump back by more than max_step_s is a reset
    // of the sender's clock: measure from the new stamps on.
    step.stamp_ok = false;
    step.dt_s = period_estimate_s_;
    previous_t_s_ = dt_s < -params_.max_step_s ? t_s : previous_t_s_ + period_estimate_s_;
    return step;
  }
  previous_t_s_ = t_s;
  if (dt_s > params_.max_step_s) {
    step.dt_s = params_.max_step_s;
    step.gap_s = dt_s - params_.max_step_s;
    return step;
  }
  // A slow running estimate of the period (for the stamps that are unusable), ~100 samples,
  // started at the first measured step rather than at the nominal guess.
  period_estimate_s_ = has_measured_period_ ? period_estimate_s_ + 0.01 * (dt_s - period_estimate_s_) : dt_s;
  has_measured_period_ = true;
  step.dt_s = dt_s;
  return step;
}

SampleAdmission admitSample(const ImuSample& sample, const SensorLimits& limits, SampleClock& clock,
                            RejectionCounts& counts) {
  SampleAdmission admission;
  ++counts.samples;
  admission.valid = checkSample(sample, limits);
  if (!admission.valid.gyro_ok) ++counts.bad_gyro;
  if (!admission.valid.accel_ok) ++counts.bad_accel;
  if (!admission.valid.mag_ok) ++counts.bad_mag;
  admission.step = clock.advance(sample.t_s);
  if (!admission.step.stamp_ok) ++counts.bad_time;
  if (admission.step.gap_s > 0.0) ++counts.gaps;
  return admission;
}

}  // namespace armtracker
