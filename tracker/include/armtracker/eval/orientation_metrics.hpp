#pragma once
// Orientation error metrics as the BROAD benchmark defines them (Laidig et al., Data 6(7):72,
// 2021): with the error quaternion in the earth frame e = q_est ⊗ q_ref⁻¹,
//   total       = 2·acos(|e_w|)
//   heading     = 2·atan(|e_z / e_w|)
//   inclination = 2·acos(√(e_w² + e_z²))
// each an RMSE in degrees over the samples that count (movement = 1, reference finite).
#include <Eigen/Geometry>
#include <cstddef>
#include <span>

namespace armtracker::eval {

struct OrientationErrorDeg {
  double total = 0.0;
  double heading = 0.0;
  double inclination = 0.0;
};

OrientationErrorDeg errorAnglesDeg(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_ref);

struct OrientationRmse {
  OrientationErrorDeg rmse_deg{};
  std::size_t samples = 0;  // samples that counted
};

// `movement` may be empty (every sample counts). Sizes must match otherwise.
OrientationRmse orientationRmse(std::span<const Eigen::Quaterniond> estimate, std::span<const Eigen::Quaterniond> truth,
                                std::span<const unsigned char> movement);

}  // namespace armtracker::eval
