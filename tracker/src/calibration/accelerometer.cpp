#include "armtracker/calibration/accelerometer.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace armtracker::calibration {

namespace {

// Parameter vector: bias (3), diagonal of S (3), then for kBiasScaleMisalignment the
// upper off-diagonal S(0,1), S(0,2), S(1,2) (3).
constexpr int kBiasScaleUnknowns = 6;
constexpr int kMisalignmentUnknowns = 9;
constexpr std::array<std::array<int, 2>, 3> kOffDiagonal = {{{0, 1}, {0, 2}, {1, 2}}};

bool paramsValid(const AccelCalibrationParams& params) {
  return std::isfinite(params.gravity_mps2) && params.gravity_mps2 > 0.0 && params.min_poses >= 1 &&
         params.min_reciprocal_condition > 0.0 && params.min_reciprocal_condition <= 1.0 &&
         std::isfinite(params.max_rms_residual_mps2) && params.max_rms_residual_mps2 > 0.0 &&
         params.max_iterations >= 1 && params.step_tolerance > 0.0 && params.step_tolerance < 1.0 &&
         std::isfinite(params.accel_saturation_mps2) && params.accel_saturation_mps2 > 0.0;
}

AccelCalibration fromParameters(const Eigen::VectorXd& p) {
  AccelCalibration calibration;
  calibration.bias_sensor_mps2 = p.head<3>();
  calibration.scale_misalignment = Eigen::Matrix3d::Zero();
  calibration.scale_misalignment.diagonal() = p.segment<3>(3);
  if (p.size() == kMisalignmentUnknowns) {
    for (int i = 0; i < 3; ++i) {
      calibration.scale_misalignment(kOffDiagonal[i][0], kOffDiagonal[i][1]) = p[6 + i];
    }
  }
  return calibration;
}

// Residuals r_i = |S (a_i − b)| − g and their Jacobian with respect to p. With v = S d,
// d = a − b, e = v / |v|: ∂r/∂b = −eᵀ S and ∂r/∂S_jk = e_j d_k.
void residualsAndJacobian(const std::vector<Eigen::Vector3d>& poses_mps2, const Eigen::VectorXd& p,
                          double gravity_mps2, Eigen::VectorXd& residuals_mps2, Eigen::MatrixXd& jacobian) {
  const AccelCalibration calibration = fromParameters(p);
  const Eigen::Matrix3d& scale = calibration.scale_misalignment;
  const Eigen::Index count = static_cast<Eigen::Index>(poses_mps2.size());
  residuals_mps2.resize(count);
  jacobian.resize(count, p.size());
  for (Eigen::Index i = 0; i < count; ++i) {
    const Eigen::Vector3d offset_mps2 = poses_mps2[static_cast<std::size_t>(i)] - calibration.bias_sensor_mps2;
    const Eigen::Vector3d calibrated_mps2 = scale * offset_mps2;
    const double norm_mps2 = calibrated_mps2.norm();
    residuals_mps2[i] = norm_mps2 - gravity_mps2;
    // A pose at the bias itself has no direction; its row is zero (it adds no information).
    const Eigen::Vector3d direction =
        norm_mps2 > 0.0 ? Eigen::Vector3d(calibrated_mps2 / norm_mps2) : Eigen::Vector3d::Zero();
    jacobian.block<1, 3>(i, 0) = -direction.transpose() * scale;
    for (int k = 0; k < 3; ++k) jacobian(i, 3 + k) = direction[k] * offset_mps2[k];
    if (p.size() == kMisalignmentUnknowns) {
      for (int j = 0; j < 3; ++j) {
        jacobian(i, 6 + j) = direction[kOffDiagonal[j][0]] * offset_mps2[kOffDiagonal[j][1]];
      }
    }
  }
}

// Per-parameter scale that makes the Jacobian's columns comparable: the bias in units of g
// (∂r/∂b ~ 1, ∂r/∂S ~ g).
Eigen::VectorXd columnScale(Eigen::Index unknowns, double gravity_mps2) {
  Eigen::VectorXd column_scale = Eigen::VectorXd::Ones(unknowns);
  column_scale.head<3>().setConstant(gravity_mps2);
  return column_scale;
}

double reciprocalCondition(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& column_scale) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian * column_scale.asDiagonal());
  const Eigen::VectorXd singular_values = svd.singularValues();
  const double largest = singular_values.maxCoeff();
  return largest > 0.0 ? singular_values.minCoeff() / largest : 0.0;
}

}  // namespace

Eigen::Vector3d applyAccelCalibration(const AccelCalibration& calibration, const Eigen::Vector3d& accel_raw_mps2) {
  return calibration.scale_misalignment * (accel_raw_mps2 - calibration.bias_sensor_mps2);
}

AccelCalibrationResult calibrateAccelerometer(std::span<const Eigen::Vector3d> pose_means_sensor_mps2,
                                              const AccelCalibrationParams& params) {
  AccelCalibrationResult result;
  if (!paramsValid(params)) {
    result.status = AccelCalibrationStatus::kInvalidParams;
    return result;
  }
  std::vector<Eigen::Vector3d> poses_mps2;
  for (const Eigen::Vector3d& pose_mps2 : pose_means_sensor_mps2) {
    if (pose_mps2.allFinite() && pose_mps2.norm() < params.accel_saturation_mps2 && pose_mps2.norm() > 0.0) {
      poses_mps2.push_back(pose_mps2);
    } else {
      ++result.rejected_poses;
    }
  }
  result.used_poses = poses_mps2.size();
  const int unknowns = params.model == AccelModel::kBiasScale ? kBiasScaleUnknowns : kMisalignmentUnknowns;
  if (poses_mps2.size() < std::max(params.min_poses, static_cast<std::size_t>(unknowns))) {
    result.status = AccelCalibrationStatus::kTooFewPoses;
    return result;
  }

  // Start from no bias and a common scale that makes the mean norm g: within a few percent
  // of the answer for any MEMS accelerometer read in m/s² (zero-g offsets are ~50 mg,
  // sensitivity errors ~3 %: MPU-6000 datasheet §6.2), where LM converges in a few steps.
  double mean_norm_mps2 = 0.0;
  for (const Eigen::Vector3d& pose_mps2 : poses_mps2) mean_norm_mps2 += pose_mps2.norm();
  mean_norm_mps2 /= static_cast<double>(poses_mps2.size());
  Eigen::VectorXd p = Eigen::VectorXd::Zero(unknowns);
  p.segment<3>(3).setConstant(params.gravity_mps2 / mean_norm_mps2);

  const Eigen::VectorXd column_scale = columnScale(unknowns, params.gravity_mps2);
  Eigen::VectorXd residuals_mps2;
  Eigen::MatrixXd jacobian;
  residualsAndJacobian(poses_mps2, p, params.gravity_mps2, residuals_mps2, jacobian);
  result.reciprocal_condition = reciprocalCondition(jacobian, column_scale);
  if (!(result.reciprocal_condition >= params.min_reciprocal_condition)) {
    result.status = AccelCalibrationStatus::kDegeneratePoses;
    return result;
  }

  // Levenberg–Marquardt with Marquardt's diagonal scaling (Nocedal & Wright, Numerical
  // Optimization, 2nd ed., §10.3): a Gauss–Newton step when the cost falls, a damped,
  // shorter one when it does not.
  double cost = residuals_mps2.squaredNorm();
  double damping = 1e-3;
  bool converged = false;
  Eigen::VectorXd trial_residuals_mps2;
  Eigen::MatrixXd trial_jacobian;
  while (result.iterations < params.max_iterations && !converged) {
    ++result.iterations;
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd gradient = jacobian.transpose() * residuals_mps2;
    Eigen::MatrixXd damped = normal;
    damped.diagonal() += damping * normal.diagonal();
    const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
    const Eigen::VectorXd trial = p + step;
    residualsAndJacobian(poses_mps2, trial, params.gravity_mps2, trial_residuals_mps2, trial_jacobian);
    const double trial_cost = trial_residuals_mps2.squaredNorm();
    if (trial_cost <= cost) {
      const double largest_change = (step.cwiseQuotient(column_scale)).cwiseAbs().maxCoeff();
      p = trial;
      cost = trial_cost;
      residuals_mps2 = trial_residuals_mps2;
      jacobian = trial_jacobian;
      damping = std::max(damping * 0.1, 1e-12);
      converged = largest_change < params.step_tolerance;
    } else {
      damping *= 10.0;
      // No damping finds a lower cost: p is a minimum to rounding.
      converged = damping > 1e12;
    }
  }

  result.calibration = fromParameters(p);
  // Only the norm is constrained: flipping the sign of a row of S changes nothing, so make
  // the diagonal positive (S then is the unique upper-triangular factor, see the header).
  Eigen::Matrix3d& scale = result.calibration.scale_misalignment;
  for (int row = 0; row < 3; ++row) {
    if (scale(row, row) < 0.0) scale.row(row) *= -1.0;
  }
  result.rms_residual_mps2 = std::sqrt(cost / static_cast<double>(poses_mps2.size()));
  result.max_abs_residual_mps2 = residuals_mps2.cwiseAbs().maxCoeff();
  if (!converged) {
    result.status = AccelCalibrationStatus::kNotConverged;
  } else if (result.rms_residual_mps2 > params.max_rms_residual_mps2) {
    result.status = AccelCalibrationStatus::kPoorFit;
  } else {
    result.status = AccelCalibrationStatus::kOk;
  }
  return result;
}

}  // namespace armtracker::calibration
