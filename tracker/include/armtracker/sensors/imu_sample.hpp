#pragma once
// One 9-axis IMU sample and the checks that keep bad readings out of every filter.
#include <Eigen/Core>
#include <cstdint>

namespace armtracker {

struct ImuSample {
  double t_s = 0.0;                                         // sample time stamp, s
  Eigen::Vector3d gyro_sensor_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sensor_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d mag_sensor_ut = Eigen::Vector3d::Zero();
};

// What a sensor can sensibly report. A reading with a non-finite component, or one at or
// beyond the range (a clipped, saturated axis), is unusable.
struct SensorLimits {
  // UM7: ±2000 °/s gyro range (datasheet) → 34.9 rad/s; a little below, as clipping
  // happens at the rail. Range (0, ∞).
  double gyro_saturation_rad_s = 34.0;
  // UM7 accelerometer ±8 g → 78.5 m/s²; BROAD's IMU ±16 g. Default 15.5 g covers both
  // ranges' usable part. Range (0, ∞).
  double accel_saturation_mps2 = 152.0;
  // Earth's field is 25–65 µT; beyond 2000 µT a magnetometer is saturated. Range (0, ∞).
  double mag_saturation_ut = 2000.0;
};

// Which parts of a sample may be used. A filter predicts only with a usable gyro, and
// corrects only with a usable accelerometer / magnetometer reading.
struct SampleValidity {
  bool time_ok = false;
  bool gyro_ok = false;
  bool accel_ok = false;
  bool mag_ok = false;
};

SampleValidity checkSample(const ImuSample& sample, const SensorLimits& limits);

// Counts of what was rejected, for diagnostics and reports.
struct RejectionCounts {
  std::uint64_t samples = 0;
  std::uint64_t bad_time = 0;       // non-finite or non-increasing stamp
  std::uint64_t bad_gyro = 0;       // non-finite or saturated
  std::uint64_t bad_accel = 0;
  std::uint64_t bad_mag = 0;
  std::uint64_t gaps = 0;           // dt beyond SampleClock's max_step_s
};

// Turns time stamps into a safe integration step. Jitter is kept as measured (dt is the
// actual stamp difference); a non-increasing or non-finite stamp gets the nominal period
// (the sample is still used: its readings are valid, only its stamp is not); a gap longer
// than max_step_s is integrated over max_step_s only, because one rate sample says nothing
// about the motion across a long dropout; the filter inflates its uncertainty for the
// full gap instead (see `gap_s`).
struct SampleClockParams {
  double nominal_period_s = 0.01;  // used until two good stamps arrive; (0, 1]
  double max_step_s = 0.1;          // longest step one gyro sample is integrated over; (0, 10]
};

class SampleClock {
 public:
  struct Step {
    double dt_s = 0.0;   // integration step for this sample (0 for the very first sample)
    double gap_s = 0.0;  // elapsed time beyond dt_s that was not integrated (a dropout)
    bool stamp_ok = true;
  };
  explicit SampleClock(SampleClockParams params = {}) : params_(params) {}
  Step advance(double t_s);
  void reset() { *this = SampleClock(params_); }
  double periodEstimate_s() const { return period_estimate_s_; }

 private:
  SampleClockParams params_;
  bool has_previous_ = false;
  bool has_measured_period_ = false;
  double previous_t_s_ = 0.0;
  double period_estimate_s_ = params_.nominal_period_s;
};

// What every filter does first with a sample: check each sensor, turn the stamp into a step,
// and count what it rejects.
struct SampleAdmission {
  SampleValidity valid{};
  SampleClock::Step step{};
};
SampleAdmission admitSample(const ImuSample& sample, const SensorLimits& limits, SampleClock& clock,
                            RejectionCounts& counts);

}  // namespace armtracker
