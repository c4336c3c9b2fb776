#include "armtracker/tracking/tpose_window_search.hpp"

#include <cmath>

#include "armtracker/math/so3.hpp"

namespace armtracker {

TPoseMeans tposeMeans(std::span<const ImuSample> window) {
  TPoseMeans means;
  std::size_t accel_count = 0, gyro_count = 0;
  for (const ImuSample& s : window) {
    if (s.accel_sensor_mps2.allFinite()) {
      means.accel_mps2 += s.accel_sensor_mps2;
      ++accel_count;
    }
    if (s.gyro_sensor_rad_s.allFinite()) {
      means.gyro_rad_s += s.gyro_sensor_rad_s;
      ++gyro_count;
    }
  }
  if (accel_count > 0) means.accel_mps2 /= static_cast<double>(accel_count);
  if (gyro_count > 0) means.gyro_rad_s /= static_cast<double>(gyro_count);
  return means;
}

Eigen::Quaterniond tiltAlignment(const TPoseMeans& means) {
  if (!(means.accel_mps2.norm() > 0.0)) return Eigen::Quaterniond::Identity();
  return so3::fromTwoVectors(means.accel_mps2.normalized(), Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d upperArmAxisSensor(const ArmGeometry& geometry) {
  return geometry.side == ArmSide::kLeft ? Eigen::Vector3d(-1.0, 0.0, 0.0) : Eigen::Vector3d(1.0, 0.0, 0.0);
}

TPoseWindowSearch::TPoseWindowSearch(double window_s, const Eigen::Vector3d& upper_arm_axis_sensor,
                                     const calibration::TPoseWindowParams& params)
    : window_s_(window_s), upper_arm_axis_sensor_(upper_arm_axis_sensor), params_(params) {
  params_.validate();
}

void TPoseWindowSearch::reset() {
  pending_.clear();
  window_samples_.clear();
  last_check_ = {};
  best_check_ = {};
}

namespace {

// How much a failed check tells a person: held still but not horizontal says the most (raise
// the arm), then moving; a window too short for the stillness test says nothing.
int checkRank(const calibration::TPoseWindowCheck& check) {
  switch (check.status) {
    case calibration::TPoseWindowStatus::kOk: return 4;
    case calibration::TPoseWindowStatus::kNotHorizontal: return 3;
    case calibration::TPoseWindowStatus::kMoving: return 2;
    case calibration::TPoseWindowStatus::kTooShort: return 1;
  }
  return 0;
}

}  // namespace

bool TPoseWindowSearch::push(const ImuSample& sample) {
  pending_.push_back(sample);
  const double t_s = sample.t_s;
  // The latest start that still leaves a full window: drop the front while the next sample
  // would do too.
  while (pending_.size() >= 2 && t_s - pending_[1].t_s >= window_s_) pending_.pop_front();
  if (!(t_s - pending_.front().t_s >= window_s_)) return false;
  window_samples_.clear();
  const double start_s = pending_.front().t_s;
  for (const ImuSample& s : pending_) {
    if (s.t_s - start_s > window_s_) break;
    window_samples_.push_back(s);
  }
  last_check_ = calibration::checkTPoseWindow(window(), upper_arm_axis_sensor_, params_);
  const int rank = checkRank(last_check_), best_rank = checkRank(best_check_);
  // Among still windows that are not horizontal, the one closest to horizontal.
  if (rank > best_rank ||
      (rank == best_rank && last_check_.status == calibration::TPoseWindowStatus::kNotHorizontal &&
       std::abs(last_check_.upper_arm_elevation_rad) < std::abs(best_check_.upper_arm_elevation_rad))) {
    best_check_ = last_check_;
  }
  return last_check_.status == calibration::TPoseWindowStatus::kOk;
}

}  // namespace armtracker
