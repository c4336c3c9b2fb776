#include "armtracker/eval/heading_deflection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "armtracker/conventions.hpp"
#include "armtracker/math/so3.hpp"

namespace armtracker::eval {

double headingError_rad(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_true) {
  const Eigen::Quaterniond e = q_est * q_true.conjugate();
  return so3::wrapAngle(2.0 * std::atan2(e.z(), e.w()));
}

HeadingDeflection headingDeflection(std::span<const double> t_s, std::span<const Eigen::Quaterniond> q_est,
                                    std::span<const Eigen::Quaterniond> q_reference, double onset_s, double end_s) {
  if (q_est.size() != t_s.size() || q_reference.size() != t_s.size()) {
    throw std::invalid_argument("headingDeflection: " + std::to_string(t_s.size()) + " times, " +
                                std::to_string(q_est.size()) + " estimates, " + std::to_string(q_reference.size()) +
                                " references, expected one size");
  }
  if (std::isnan(onset_s) || std::isnan(end_s) || end_s < onset_s) {
    throw std::invalid_argument("headingDeflection: onset_s = " + std::to_string(onset_s) +
                                ", end_s = " + std::to_string(end_s) + ", expected numbers with end_s >= onset_s");
  }
  constexpr double kBaselineS = 1.0;
  double sum_sin = 0.0, sum_cos = 0.0;
  std::size_t baseline_samples = 0;
  std::size_t first_after = t_s.size();
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (t_s[i] >= onset_s) {
      first_after = i;
      break;
    }
    if (t_s[i] < onset_s - kBaselineS) continue;
    const double error_rad = headingError_rad(q_est[i], q_reference[i]);
    sum_sin += std::sin(error_rad);
    sum_cos += std::cos(error_rad);
    ++baseline_samples;
  }
  if (baseline_samples == 0) {
    throw std::invalid_argument("headingDeflection: no sample in the second before onset_s = " +
                                std::to_string(onset_s) + " s, expected one for the baseline");
  }
  if (first_after == t_s.size()) {
    throw std::invalid_argument("headingDeflection: no sample at or after onset_s = " + std::to_string(onset_s) +
                                " s, expected the disturbance inside the series");
  }
  const double baseline_rad = std::atan2(sum_sin, sum_cos);
  const auto deflection_deg = [&](std::size_t i) {
    return std::abs(so3::wrapAngle(headingError_rad(q_est[i], q_reference[i]) - baseline_rad)) * kDegPerRad;
  };
  HeadingDeflection out;
  out.baseline_deg = baseline_rad * kDegPerRad;
  for (std::size_t i = first_after; i < t_s.size() && t_s[i] <= end_s; ++i) out.peak_deg = std::max(out.peak_deg, deflection_deg(i));
  const auto leftAt = [&](double after_s) -> std::optional<double> {
    const auto at = std::lower_bound(t_s.begin() + static_cast<std::ptrdiff_t>(first_after), t_s.end(), end_s + after_s);
    if (at == t_s.end()) return std::nullopt;
    return deflection_deg(static_cast<std::size_t>(at - t_s.begin()));
  };
  out.left_1s_deg = leftAt(1.0);
  out.left_2s_deg = leftAt(2.0);
  out.left_5s_deg = leftAt(5.0);
  out.final_deg = deflection_deg(t_s.size() - 1);
  return out;
}

}  // namespace armtracker::eval
