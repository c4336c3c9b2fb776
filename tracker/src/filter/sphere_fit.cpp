#include "armtracker/filter/sphere_fit.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace armtracker {

void RecursiveSphereFit::add(const Eigen::Vector3d& z, double noise_std, double forget) {
  // y = |z|² has the noise 2‖z‖σ of z's component along itself.
  const double y = z.squaredNorm();
  const double weight = 1.0 / (4.0 * y * noise_std * noise_std);
  Eigen::Vector4d phi;
  phi << 2.0 * z, 1.0;
  information_ = forget * information_ + weight * phi * phi.transpose();
  moment_ = forget * moment_ + weight * y * phi;
  weighted_y_sq_ = forget * weighted_y_sq_ + weight * y * y;
  readings_ = forget * readings_ + 1.0;
}

std::optional<RecursiveSphereFit::Estimate> RecursiveSphereFit::solve(const Prior& prior, double correlated_readings) const {
  const double k_prior = prior.radius * prior.radius;
  const double centre_information = 1.0 / (prior.centre_std * prior.centre_std);
  const double k_information = 1.0 / std::pow(prior.radius_rel_std * k_prior, 2);
  Eigen::Matrix4d information = information_;
  information.diagonal() += Eigen::Vector4d(centre_information, centre_information, centre_information, k_information);
  Eigen::Vector4d moment = moment_;
  moment(3) += k_information * k_prior;
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(information);
  if (ldlt.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector4d theta = ldlt.solve(moment);
  const Eigen::Matrix4d covariance = ldlt.solve(Eigen::Matrix4d::Identity());
  if (!theta.allFinite() || !covariance.allFinite()) return std::nullopt;
  Estimate e;
  e.centre = theta.head<3>();
  // Σ w (y − φᵀθ)² = Σ w y² − 2 θᵀb + θᵀAθ over the data terms alone.
  const double ssr = weighted_y_sq_ - 2.0 * theta.dot(moment_) + theta.dot(information_ * theta);
  e.residual_per_reading = readings_ > 0.0 ? std::max(0.0, ssr) / readings_ : 0.0;
  e.centre_covariance =
      covariance.topLeftCorner<3, 3>() * (std::max(1.0, e.residual_per_reading) * std::max(1.0, correlated_readings));
  const double radius_sq = theta(3) + e.centre.squaredNorm();
  e.radius = radius_sq > 0.0 ? std::sqrt(radius_sq) : 0.0;
  return e;
}

}  // namespace armtracker
