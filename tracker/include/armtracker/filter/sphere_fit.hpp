#pragma once
// A recursive least-squares sphere fit: the online hard-iron estimate of the robust filter
// (robust_ukf_mag.cpp). A magnetometer in a homogeneous field reads z = B_sensor + c with
// ‖B_sensor‖ constant, so ‖z − c‖ = r in every orientation: |z|² = 2 z·c + k, k = r² − |c|²,
// linear in θ = [c, k]. Each reading adds its row to the information matrix and moment, the
// old ones fading by a forgetting factor, and a prior (centre 0, radius near a given value)
// keeps the fit solvable while the sensor has not turned enough to tell the centre.
//
// The fit says how well the model holds: the weighted squared residual per reading is ~1 when
// the field is homogeneous and the reading noise is as stated, and grows when it is not (a
// room whose field strength changes from place to place, an iron object nearby), so a
// caller can refuse an estimate the data do not support.
#include <Eigen/Core>
#include <optional>

namespace armtracker {

class RecursiveSphereFit {
 public:
  struct Estimate {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();               // the hard iron, sensor units
    Eigen::Matrix3d centre_covariance = Eigen::Matrix3d::Zero();    // inflated by the residual when > 1
    double radius = 0.0;                                             // the field strength
    double residual_per_reading = 0.0;  // weighted squared residual over the readings' weight
  };
  struct Prior {
    double centre_std = 1.0;       // > 0
    double radius = 1.0;           // > 0
    double radius_rel_std = 0.2;   // of r², > 0
  };

  void reset() { *this = RecursiveSphereFit{}; }
  // One reading z with per-axis noise noise_std; the earlier ones are weighted by forget ∈ (0, 1].
  void add(const Eigen::Vector3d& z, double noise_std, double forget);
  // The fit with the prior; empty if the system is singular. Readings come faster than their
  // errors change (soft iron, an inhomogeneous field): correlated_readings, ≥ 1, is how many
  // make one independent error, and the centre's covariance is inflated by it.
  std::optional<Estimate> solve(const Prior& prior, double correlated_readings) const;
  double readings() const { return readings_; }  // the forgotten count of readings

 private:
  Eigen::Matrix4d information_ = Eigen::Matrix4d::Zero();
  Eigen::Vector4d moment_ = Eigen::Vector4d::Zero();
  double weighted_y_sq_ = 0.0;  // Σ w y²
  double readings_ = 0.0;
};

}  // namespace armtracker
