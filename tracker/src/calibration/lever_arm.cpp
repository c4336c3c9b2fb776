#include "armtracker/calibration/lever_arm.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "armtracker/filter/param_checks.hpp"

namespace armtracker::calibration {

void LeverArmParams::validate() const {
  requireInRange("lever_arm.prior_yaw_std_rad", prior_yaw_std_rad, 0.0, kPi / 4, true);
  requireInRange("lever_arm.systematic_accel_mps2", systematic_accel_mps2, 0.0, 10.0, true);
  requireInRange("lever_arm.max_yaw_rad", max_yaw_rad, 0.0, kPi / 2, true);
  if (jackknife_blocks < 3 || jackknife_blocks > 100) {
    throw std::invalid_argument("lever_arm.jackknife_blocks = " + std::to_string(jackknife_blocks) +
                                ", expected a value in [3, 100]");
  }
  requireInRange("lever_arm.min_lever_fraction", min_lever_fraction, 0.0, 1.0);
  requireInRange("lever_arm.max_lever_fraction", max_lever_fraction, min_lever_fraction, 2.0);
}

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d cross(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// The bone axis of a fitted r, in the tilt-aligned frame: the direction in the plane of r
// and the case normal z_IMU that is horizontal, with the lever's length along it.
struct BoneAxis {
  double yaw_rad = 0.0;
  double along_m = 0.0;  // signed: positive when it points the way the side's +x does
  Eigen::Vector3d horizontal_arm = Eigen::Vector3d::Zero();
};

std::optional<BoneAxis> boneAxis(const Eigen::Vector3d& lever_sensor_m, const Eigen::Quaterniond& q_arm_from_imu_tilt,
                                 double side_sign) {
  const Eigen::Vector3d r = q_arm_from_imu_tilt * lever_sensor_m;
  const Eigen::Vector3d n = q_arm_from_imu_tilt * Eigen::Vector3d::UnitZ();
  if (!(std::abs(n.z()) > 0.5)) return std::nullopt;  // z_IMU is not the hinge: not this mounting
  const Eigen::Vector3d u = r - (r.z() / n.z()) * n;
  BoneAxis axis;
  axis.horizontal_arm = u;
  axis.along_m = side_sign * u.x() >= 0.0 ? u.norm() : -u.norm();
  axis.yaw_rad = std::atan2(side_sign * u.y(), side_sign * u.x());
  return axis;
}

std::optional<Vec6> solve(const Mat6& lhs, const Vec6& rhs) {
  const Eigen::LDLT<Mat6> ldlt(lhs);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) return std::nullopt;
  Vec6 x = ldlt.solve(rhs);
  if (!x.allFinite()) return std::nullopt;
  return x;
}

}  // namespace

LeverArmEstimator::LeverArmEstimator(const Eigen::Vector3d& gyro_bias_rad_s, double gravity_mps2,
                                     const Eigen::Quaterniond& q_arm_from_imu_tilt, const ArmGeometry& geometry,
                                     const LeverArmParams& params)
    : gyro_bias_rad_s_(gyro_bias_rad_s),
      gravity_enu_mps2_(0.0, 0.0, gravity_mps2),
      q_arm_from_imu_tilt_(q_arm_from_imu_tilt),
      geometry_(geometry),
      params_(params) {
  params_.validate();
  blocks_.reserve(2 * params_.jackknife_blocks + 1);
}

void LeverArmEstimator::add(const ImuSample& s, const Eigen::Quaterniond& q_enu_from_imu, const ImuSample& next) {
  const double dt_s = next.t_s - s.t_s;
  if (!(dt_s > 0.0 && dt_s <= 0.1) || !s.gyro_sensor_rad_s.allFinite() || !next.gyro_sensor_rad_s.allFinite() ||
      !s.accel_sensor_mps2.allFinite() || !q_enu_from_imu.coeffs().allFinite()) {
    return;
  }
  const Eigen::Vector3d rate = 0.5 * (s.gyro_sensor_rad_s + next.gyro_sensor_rad_s) - gyro_bias_rad_s_;
  const Eigen::Vector3d rate_dot = (next.gyro_sensor_rad_s - s.gyro_sensor_rad_s) / dt_s;
  Eigen::Matrix<double, 3, 6> j;
  j << cross(rate_dot) + cross(rate) * cross(rate), Eigen::Matrix3d::Identity();
  const Eigen::Vector3d residual_force = s.accel_sensor_mps2 - q_enu_from_imu.conjugate() * gravity_enu_mps2_;
  if (blocks_.empty() || in_last_block_ == block_intervals_) {
    if (blocks_.size() == 2 * params_.jackknife_blocks) {
      // Twice as many full blocks as the jackknife needs: merge neighbours, doubling their length.
      for (std::size_t b = 0; b < params_.jackknife_blocks; ++b) {
        blocks_[b].lhs = blocks_[2 * b].lhs + blocks_[2 * b + 1].lhs;
        blocks_[b].rhs = blocks_[2 * b].rhs + blocks_[2 * b + 1].rhs;
      }
      blocks_.resize(params_.jackknife_blocks);
      block_intervals_ *= 2;
    }
    blocks_.emplace_back();
    in_last_block_ = 0;
  }
  Normal& block = blocks_.back();
  block.lhs.noalias() += j.transpose() * j;
  block.rhs.noalias() += j.transpose() * residual_force;
  ++in_last_block_;
  ++intervals_;
}

LeverArmFit LeverArmEstimator::fit() const {
  LeverArmFit fit;
  fit.samples = intervals_;
  const auto refuse = [&fit](std::string why) {
    fit.valid = false;
    fit.refusal = std::move(why);
    return fit;
  };
  const std::size_t min_blocks = params_.jackknife_blocks;
  if (intervals_ == 0) return refuse("no samples after the T-pose");
  if (intervals_ < 10 * min_blocks) return refuse("too few samples after the T-pose");
  Mat6 lhs = Mat6::Zero();
  Vec6 rhs = Vec6::Zero();
  for (const Normal& nb : blocks_) {
    lhs += nb.lhs;
    rhs += nb.rhs;
  }
  const double side_sign = geometry_.side == ArmSide::kRight ? 1.0 : -1.0;
  const std::optional<Vec6> x = solve(lhs, rhs);
  if (!x) return refuse("the motion does not determine the lever arm (too little rotation)");
  fit.lever_sensor_m = x->head<3>();
  fit.accel_bias_sensor_mps2 = x->tail<3>();
  const std::optional<BoneAxis> axis = boneAxis(fit.lever_sensor_m, q_arm_from_imu_tilt_, side_sign);
  if (!axis) return refuse("z_IMU is not near the T-pose's vertical: the case is not on the hinge axis");
  fit.yaw_fit_rad = axis->yaw_rad;
  const double lo = params_.min_lever_fraction * geometry_.upper_arm_length_m;
  const double hi = params_.max_lever_fraction * geometry_.upper_arm_length_m;
  if (!(axis->along_m >= lo && axis->along_m <= hi)) {
    return refuse("the fitted lever along the bone, " + std::to_string(axis->along_m) + " m, is outside [" +
                  std::to_string(lo) + ", " + std::to_string(hi) + "] m: not a rotation about a fixed shoulder");
  }

  // Jackknife: leave each block out in turn (a partly filled last block is a part too).
  const double parts = static_cast<double>(blocks_.size());
  double mean = 0.0;
  std::vector<double> leave_one_out;
  leave_one_out.reserve(blocks_.size());
  for (const Normal& nb : blocks_) {
    const std::optional<Vec6> xr = solve(lhs - nb.lhs, rhs - nb.rhs);
    const std::optional<BoneAxis> ar = xr ? boneAxis(xr->head<3>(), q_arm_from_imu_tilt_, side_sign) : std::nullopt;
    if (!ar) return refuse("a part of the recording alone does not determine the lever arm");
    leave_one_out.push_back(ar->yaw_rad);
    mean += ar->yaw_rad / parts;
  }
  double jackknife_var = 0.0;
  for (const double yaw : leave_one_out) jackknife_var += (yaw - mean) * (yaw - mean);
  jackknife_var *= (parts - 1.0) / parts;

  // Signal: how much acceleration a yaw of the bone component of r about the vertical makes.
  const Eigen::Vector3d up_sensor = q_arm_from_imu_tilt_.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d bone_sensor = q_arm_from_imu_tilt_.conjugate() * axis->horizontal_arm;
  const Eigen::Vector3d d_lever = up_sensor.cross(bone_sensor);
  // Σ|A d|² = dᵀ (Σ AᵀA) d, and Σ AᵀA is the normal matrix's lever block.
  const double signal_sq = d_lever.dot(lhs.topLeftCorner<3, 3>() * d_lever);
  fit.yaw_signal_mps2 = std::sqrt(std::max(signal_sq, 0.0) / static_cast<double>(intervals_));
  if (!(fit.yaw_signal_mps2 > 0.0)) return refuse("the motion carries no lever signal");
  const double systematic = params_.systematic_accel_mps2 / fit.yaw_signal_mps2;
  const double var = jackknife_var + systematic * systematic;
  fit.yaw_std_rad = std::sqrt(var);
  // A noisy fit far out is shrunk by the prior below; a sharp one far out is a wrong model.
  if (std::abs(fit.yaw_fit_rad) > params_.max_yaw_rad && std::abs(fit.yaw_fit_rad) > 3.0 * fit.yaw_std_rad) {
    return refuse("the fitted yaw, " + std::to_string(fit.yaw_fit_rad * kDegPerRad) + "° ± " +
                  std::to_string(fit.yaw_std_rad * kDegPerRad) + "°, is beyond " +
                  std::to_string(params_.max_yaw_rad * kDegPerRad) + "°: the case is not on the hinge's line");
  }
  const double prior_var = params_.prior_yaw_std_rad * params_.prior_yaw_std_rad;
  fit.yaw_applied_rad = prior_var / (prior_var + var) * fit.yaw_fit_rad;
  fit.valid = true;
  return fit;
}

}  // namespace armtracker::calibration
