#include "armtracker/eval/orientation_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "armtracker/conventions.hpp"

namespace armtracker::eval {

OrientationErrorDeg errorAnglesDeg(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_ref) {
  const Eigen::Quaterniond e = (q_est * q_ref.inverse()).normalized();
  OrientationErrorDeg out;
  if (!e.coeffs().allFinite()) {
    // std::min(1.0, NaN) is 1.0: without this a NaN estimate would score a perfect 0°.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  const double w = std::abs(e.w());
  out.total = 2.0 * std::acos(std::min(1.0, w)) * kDegPerRad;
  // 2·atan(|e_z / e_w|) written with atan2 so e_w = 0 (a 180° error) is defined.
  out.heading = 2.0 * std::atan2(std::abs(e.z()), w) * kDegPerRad;
  out.inclination = 2.0 * std::acos(std::min(1.0, std::sqrt(e.w() * e.w() + e.z() * e.z()))) * kDegPerRad;
  return out;
}

OrientationRmse orientationRmse(std::span<const Eigen::Quaterniond> estimate, std::span<const Eigen::Quaterniond> truth,
                                std::span<const unsigned char> movement) {
  if (estimate.size() != truth.size() || (!movement.empty() && movement.size() != truth.size())) {
    throw std::invalid_argument("orientationRmse: estimate, truth and movement differ in length");
  }
  double sum_total = 0.0, sum_heading = 0.0, sum_inclination = 0.0;
  OrientationRmse out;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!movement.empty() && movement[i] == 0) continue;
    // A NaN estimate is not skipped: it makes the RMSE NaN, so a broken filter shows.
    if (!truth[i].coeffs().allFinite()) continue;
    const OrientationErrorDeg e = errorAnglesDeg(estimate[i], truth[i]);
    sum_total += e.total * e.total;
    sum_heading += e.heading * e.heading;
    sum_inclination += e.inclination * e.inclination;
    ++out.samples;
  }
  if (out.samples > 0) {
    const double n = static_cast<double>(out.samples);
    out.rmse_deg = {std::sqrt(sum_total / n), std::sqrt(sum_heading / n), std::sqrt(sum_inclination / n)};
  }
  return out;
}

}  // namespace armtracker::eval
