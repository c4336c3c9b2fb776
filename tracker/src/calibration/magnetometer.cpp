#include "armtracker/calibration/magnetometer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <optional>
#include <vector>

#include "armtracker/conventions.hpp"

namespace armtracker::calibration {

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector10d = Eigen::Matrix<double, 10, 1>;
using Matrix10d = Eigen::Matrix<double, 10, 10>;

constexpr int kCoverageBands = 6;
constexpr int kCoverageAzimuthSectors = 8;

bool paramsValid(const MagCalibrationParams& params) {
  return params.min_samples >= 10 && params.min_coverage_fraction > 0.0 && params.min_coverage_fraction <= 1.0 &&
         params.max_relative_rms_residual > 0.0 && params.max_relative_rms_residual <= 1.0 &&
         params.max_axis_ratio >= 1.0 && std::isfinite(params.max_axis_ratio) && params.mag_saturation_ut > 0.0 &&
         std::isfinite(params.mag_saturation_ut);
}

// The quadric u'Au + 2b'u + d = 0 as an ellipsoid (u − centre)' shape (u − centre) = 1.
struct Ellipsoid {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d shape = Eigen::Matrix3d::Identity();
};

// Li & Griffiths (2004), §3: minimise |D v|² subject to vᵀ C v = 1, where C encodes
// 4J − I² = 1 (I = a + b + c, J = ab + bc + ca − f² − g² − h²); 4J − I² > 0 guarantees the
// quadric is an ellipsoid (their Theorem 1, k = 4). The coefficient vector is
// v = (a, b, c, f, g, h, p, q, r, d) of a x² + b y² + c z² + 2f yz + 2g xz + 2h xy
// + 2p x + 2q y + 2r z + d = 0. The points are expected centred and scaled to unit RMS
// radius, which keeps the 10×10 scatter matrix well conditioned.
std::optional<Ellipsoid> fitEllipsoidLiGriffiths(const std::vector<Eigen::Vector3d>& points) {
  Matrix10d scatter = Matrix10d::Zero();
  for (const Eigen::Vector3d& u : points) {
    Vector10d row;
    row << u.x() * u.x(), u.y() * u.y(), u.z() * u.z(), 2.0 * u.y() * u.z(), 2.0 * u.x() * u.z(),
        2.0 * u.x() * u.y(), 2.0 * u.x(), 2.0 * u.y(), 2.0 * u.z(), 1.0;
    scatter.selfadjointView<Eigen::Lower>().rankUpdate(row);
  }
  scatter = scatter.selfadjointView<Eigen::Lower>();
  const Matrix6d s11 = scatter.topLeftCorner<6, 6>();
  const Eigen::Matrix<double, 6, 4> s12 = scatter.topRightCorner<6, 4>();
  const Eigen::Matrix4d s22 = scatter.bottomRightCorner<4, 4>();

  // S22 holds the linear terms' scatter; it is singular when the points lie in a plane,
  // and then no ellipsoid is determined.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> s22_eigen(s22);
  const Eigen::Vector4d s22_values = s22_eigen.eigenvalues();
  if (!(s22_values.minCoeff() > 1e-10 * s22_values.maxCoeff())) return std::nullopt;
  const Eigen::Matrix<double, 4, 6> linear_from_quadratic = -s22.ldlt().solve(s12.transpose());
  const Matrix6d reduced = s11 + s12 * linear_from_quadratic;

  Matrix6d constraint = Matrix6d::Zero();
  constraint.topLeftCorner<3, 3>() << -1.0, 1.0, 1.0, 1.0, -1.0, 1.0, 1.0, 1.0, -1.0;
  constraint.bottomRightCorner<3, 3>() = -4.0 * Eigen::Matrix3d::Identity();
  // C1⁻¹ (S11 − S12 S22⁻¹ S21) v1 = λ v1; the solution is the eigenvector of the single
  // positive eigenvalue (Li & Griffiths, §3, eq. 15 and Theorem 2).
  const Eigen::EigenSolver<Matrix6d> eigen(constraint.inverse() * reduced);
  int best = -1;
  double best_value = 0.0;
  for (int i = 0; i < 6; ++i) {
    const std::complex<double> value = eigen.eigenvalues()[i];
    if (std::abs(value.imag()) > 1e-9 * std::abs(value.real())) continue;
    if (value.real() > best_value) {
      best_value = value.real();
      best = i;
    }
  }
  if (best < 0) return std::nullopt;
  const Vector6d v1 = eigen.eigenvectors().col(best).real();
  const Eigen::Vector4d v2 = linear_from_quadratic * v1;

  Eigen::Matrix3d quadratic;
  quadratic << v1[0], v1[5], v1[4], v1[5], v1[1], v1[3], v1[4], v1[3], v1[2];
  Eigen::Vector3d linear = v2.head<3>();
  double constant = v2[3];
  // The eigenvector's sign is arbitrary; choose the one with a positive definite A.
  if (quadratic.trace() < 0.0) {
    quadratic = -quadratic;
    linear = -linear;
    constant = -constant;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> quadratic_eigen(quadratic);
  if (!(quadratic_eigen.eigenvalues().minCoeff() > 0.0)) return std::nullopt;
  Ellipsoid ellipsoid;
  ellipsoid.centre = -quadratic.ldlt().solve(linear);
  // (u − c)' A (u − c) = c' A c − d; a non-positive right side is an empty (imaginary) ellipsoid.
  const double level = ellipsoid.centre.dot(quadratic * ellipsoid.centre) - constant;
  if (!(level > 0.0)) return std::nullopt;
  ellipsoid.shape = quadratic / level;
  return ellipsoid;
}

}  // namespace

double sphereCoverageFraction(std::span<const Eigen::Vector3d> vectors) {
  std::array<bool, kCoverageBands * kCoverageAzimuthSectors> hit{};
  for (const Eigen::Vector3d& v : vectors) {
    const double norm = v.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) continue;
    const double z = v.z() / norm;
    const int band = std::clamp(static_cast<int>(std::floor((z + 1.0) * 0.5 * kCoverageBands)), 0, kCoverageBands - 1);
    const double azimuth_rad = std::atan2(v.y(), v.x());  // (-π, π]
    const double turns = (azimuth_rad + kPi) / (2.0 * kPi);  // [0, 1]
    const int sector =
        std::clamp(static_cast<int>(std::floor(turns * kCoverageAzimuthSectors)), 0, kCoverageAzimuthSectors - 1);
    hit[static_cast<std::size_t>(band * kCoverageAzimuthSectors + sector)] = true;
  }
  const auto count = std::count(hit.begin(), hit.end(), true);
  return static_cast<double>(count) / static_cast<double>(hit.size());
}

Eigen::Vector3d applyMagCalibration(const MagCalibration& calibration, const Eigen::Vector3d& mag_raw_ut) {
  return calibration.soft_iron_correction * (mag_raw_ut - calibration.hard_iron_ut);
}

MagCalibrationResult calibrateMagnetometer(std::span<const Eigen::Vector3d> mag_raw_ut,
                                           const MagCalibrationParams& params) {
  MagCalibrationResult result;
  if (!paramsValid(params)) {
    result.status = MagCalibrationStatus::kInvalidParams;
    return result;
  }
  std::vector<Eigen::Vector3d> raw_ut;
  raw_ut.reserve(mag_raw_ut.size());
  for (const Eigen::Vector3d& reading_ut : mag_raw_ut) {
    if (reading_ut.allFinite() && reading_ut.cwiseAbs().maxCoeff() < params.mag_saturation_ut) {
      raw_ut.push_back(reading_ut);
    } else {
      ++result.rejected_samples;
    }
  }
  result.used_samples = raw_ut.size();
  if (raw_ut.size() < params.min_samples) {
    result.status = MagCalibrationStatus::kTooFewSamples;
    return result;
  }

  // Centre on the mean and scale to unit RMS radius before fitting (an algebraic fit is not
  // invariant to translation and scale; this keeps its conditioning independent of units).
  Eigen::Vector3d mean_ut = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& reading_ut : raw_ut) mean_ut += reading_ut;
  mean_ut /= static_cast<double>(raw_ut.size());
  double sum_sq_ut2 = 0.0;
  for (const Eigen::Vector3d& reading_ut : raw_ut) sum_sq_ut2 += (reading_ut - mean_ut).squaredNorm();
  const double scale_ut = std::sqrt(sum_sq_ut2 / static_cast<double>(raw_ut.size()));
  if (!(scale_ut > 1e-9 * std::max(1.0, mean_ut.norm()))) {
    result.status = MagCalibrationStatus::kNotEllipsoid;
    return result;
  }
  std::vector<Eigen::Vector3d> normalised;
  normalised.reserve(raw_ut.size());
  for (const Eigen::Vector3d& reading_ut : raw_ut) normalised.push_back((reading_ut - mean_ut) / scale_ut);

  const std::optional<Ellipsoid> fit = fitEllipsoidLiGriffiths(normalised);
  if (!fit) {
    result.status = MagCalibrationStatus::kNotEllipsoid;
    return result;
  }
  // Back to raw units: u = (x − mean) / scale.
  MagCalibration& calibration = result.calibration;
  calibration.hard_iron_ut = mean_ut + scale_ut * fit->centre;
  const Eigen::Matrix3d shape_per_ut2 = fit->shape / (scale_ut * scale_ut);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> shape_eigen(shape_per_ut2);
  const Eigen::Vector3d shape_values = shape_eigen.eigenvalues();  // 1 / semi-axis², ascending
  result.axis_ratio = std::sqrt(shape_values.maxCoeff() / shape_values.minCoeff());
  // Geometric mean of the semi-axes: the sphere of the ellipsoid's volume, so det W = 1.
  calibration.field_norm_ut = std::cbrt(1.0 / std::sqrt(shape_values.prod()));
  calibration.soft_iron_correction = calibration.field_norm_ut * shape_eigen.operatorSqrt();
  if (!(result.axis_ratio <= params.max_axis_ratio)) {
    result.status = MagCalibrationStatus::kNotEllipsoid;
    return result;
  }

  std::vector<Eigen::Vector3d> calibrated_ut;
  calibrated_ut.reserve(raw_ut.size());
  double sum_sq_residual_ut2 = 0.0;
  for (const Eigen::Vector3d& reading_ut : raw_ut) {
    calibrated_ut.push_back(applyMagCalibration(calibration, reading_ut));
    const double residual_ut = calibrated_ut.back().norm() - calibration.field_norm_ut;
    sum_sq_residual_ut2 += residual_ut * residual_ut;
  }
  result.rms_residual_ut = std::sqrt(sum_sq_residual_ut2 / static_cast<double>(raw_ut.size()));
  result.coverage_fraction = sphereCoverageFraction(calibrated_ut);
  // Coverage first: with few directions the residual says little, and "turn the arm more
  // ways" is the more useful message.
  if (result.coverage_fraction < params.min_coverage_fraction) {
    result.status = MagCalibrationStatus::kPoorCoverage;
  } else if (result.rms_residual_ut > params.max_relative_rms_residual * calibration.field_norm_ut) {
    result.status = MagCalibrationStatus::kPoorFit;
  } else {
    result.status = MagCalibrationStatus::kOk;
  }
  return result;
}

}  // namespace armtracker::calibration
