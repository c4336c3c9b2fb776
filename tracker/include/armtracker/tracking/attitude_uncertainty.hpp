#pragma once
// How uncertain the upper arm's attitude in G is: the covariance of its error in G, and the two
// figures a person reads from it, the 1σ of the heading (about the vertical) and of the tilt.
// `track --with-std`, the viewer's heading fan and `bench arm`'s consistency figures all take
// them from here (docs/tracking.md, "How sure the tracker is").
//
// The output is q_G_from_upperarm = A ⊗ q_enu_from_imu ⊗ M⁻¹ with A = q_G_from_enu = Y ⊗ M ⊗
// q_tpose⁻¹ (OutputFrame). With the filter's error a left perturbation in ENU, q_true =
// exp(δ) ⊗ q_est, and the T-pose estimate's q_tpose_true = exp(δ₀) ⊗ q_tpose, to first order
//   q_G_from_upperarm_true = exp(R_A (δ − δ₀)) ⊗ q_G_from_upperarm,
// a left perturbation in G with covariance R_A (P + P₀) R_Aᵀ. The filter keeps no
// cross-covariance between its error now and at the T-pose, so the two are combined as if
// independent: an overstatement where the error then persists (a heading that has not drifted
// since the T-pose is as wrong in G as it was then, and the two cancel). The mounting M and the
// yaw resets' Y are taken as exact, as is the lever-arm fit's turn.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace armtracker {

struct AttitudeUncertainty {
  // Covariance of the upper arm's attitude error in G, left perturbation, rad².
  Eigen::Matrix3d covariance_G_rad2 = Eigen::Matrix3d::Zero();
  // The vertical (ENU's up, against gravity) in G, unit: z where G is exactly level.
  Eigen::Vector3d up_G = Eigen::Vector3d::UnitZ();
};

// covariance_now_enu_rad2: the filter's attitude covariance now; covariance_reference_enu_rad2:
// at the T-pose that fixed G (zero where G is ENU itself, with --init accmag); both left
// perturbations in ENU, rad².
AttitudeUncertainty attitudeUncertaintyInG(const Eigen::Quaterniond& q_G_from_enu,
                                           const Eigen::Matrix3d& covariance_now_enu_rad2,
                                           const Eigen::Matrix3d& covariance_reference_enu_rad2);

// 1σ of the error's component about up_G (the heading), rad.
double headingStd_rad(const AttitudeUncertainty& u);
// 1σ per horizontal axis of the error (the tilt): √ of the mean of the two variances about the
// axes perpendicular to up_G, rad.
double tiltStd_rad(const AttitudeUncertainty& u);

}  // namespace armtracker
