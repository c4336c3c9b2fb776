#pragma once
// The frame G the tracker's outputs are in: the T-pose reference, the mounting alignment and
// the yaw resets, and the heading they are measured by.
#include <Eigen/Geometry>

#include "armtracker/calibration/lever_arm.hpp"

namespace armtracker {

// The mounting alignment with a valid lever-arm fit's turn: R_z(−yaw_applied) ⊗ q_tilt.
Eigen::Quaterniond leverArmMounting(const calibration::LeverArmFit& fit, const Eigen::Quaterniond& q_arm_from_imu_tilt);

// The heading of q_G_from_x: its turn about G's vertical z, rad in (−π, π], from the
// decomposition q = R_z(heading) ⊗ q_swing with q_swing about a horizontal axis (the twist
// about z: heading = 2·atan2(q_z, q_w)). The T-pose reference has heading 0. Undefined for a
// half turn about a horizontal axis (q_w = q_z = 0): 0 there.
double headingAboutVertical_rad(const Eigen::Quaterniond& q);

// The frame G the outputs are in, and how the filter's estimate is mapped into it; the batch
// (trackRecording) and the live tracker (pipeline/live_arm_tracker.hpp) both map through it, so
// they honour the T-pose reference and the yaw resets identically:
//   q_G_from_upperarm(t) = Y ⊗ M ⊗ q_tpose⁻¹ ⊗ q_enu_from_imu(t) ⊗ M⁻¹
// with q_tpose the filter's estimate at the end of the T-pose window, M = q_arm_from_imu the
// mounting alignment (tilt, and the lever-arm fit's turn in a batch) and Y = q_G_from_G0 the
// turn about the vertical that the last yaw reset made (identity before any).
//
// A yaw reset says "the arm is in the T-pose now" (docs/tracking.md, "Yaw reset"): Y is chosen
// so that the heading of q_G_from_upperarm at that sample is the T-pose's, 0. It turns G about
// its vertical only: every output's tilt (q⁻¹ ⊗ z, the gravity direction in the arm), the elbow
// angle, the filter's state and the calibration are unchanged, and positions turn with G.
class OutputFrame {
 public:
  // G0: the T-pose reference and the mounting alignment; clears any yaw reset.
  void setReference(const Eigen::Quaterniond& q_imu_tpose_from_enu, const Eigen::Quaterniond& m_arm_from_imu);
  // A better mounting alignment (the lever-arm fit sharpened): the T-pose reference and the
  // yaw resets' turn are kept.
  void setMounting(const Eigen::Quaterniond& m_arm_from_imu) { m_arm_from_imu_ = m_arm_from_imu; }
  Eigen::Quaterniond upperArmInG(const Eigen::Quaterniond& q_enu_from_imu) const;
  // The yaw reset at a sample whose estimate is q_enu_from_imu: afterwards
  // headingAboutVertical_rad(upperArmInG(q_enu_from_imu)) = 0. Where that heading is undefined
  // (the arm turned upside down: no T-pose) G is left as it is.
  void resetHeading(const Eigen::Quaterniond& q_enu_from_imu);
  const Eigen::Quaterniond& q_G_from_G0() const { return q_G_from_G0_; }
  // Y ⊗ M ⊗ q_tpose⁻¹: what turns the filter's ENU into G (its covariance too:
  // tracking/attitude_uncertainty.hpp).
  Eigen::Quaterniond q_G_from_enu() const { return (q_G_from_G0_ * m_arm_from_imu_ * q_imu_tpose_from_enu_).normalized(); }

 private:
  Eigen::Quaterniond q_imu_tpose_from_enu_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond m_arm_from_imu_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_G_from_G0_ = Eigen::Quaterniond::Identity();
};

}  // namespace armtracker
