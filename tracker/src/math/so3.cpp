#include "armtracker/math/so3.hpp"

#include <algorithm>
#include <cmath>

#include "armtracker/conventions.hpp"

namespace armtracker::so3 {

namespace {
// Below this angle the series are used; their first dropped terms are < 1e-18 here.
constexpr double kSeriesAngleRad = 0.25;
}  // namespace

Quaterniond exp(const Vector3d& rotvec_rad) {
  const double theta_sq = rotvec_rad.squaredNorm();
  double cos_half = 0.0;
  double sin_half_over_theta = 0.0;
  if (theta_sq < kSeriesAngleRad * kSeriesAngleRad) {
    // cos(θ/2) and sin(θ/2)/θ to θ⁸.
    const double t2 = theta_sq;
    cos_half = 1.0 - t2 / 8.0 * (1.0 - t2 / 48.0 * (1.0 - t2 / 120.0 * (1.0 - t2 / 224.0)));
    sin_half_over_theta = 0.5 * (1.0 - t2 / 24.0 * (1.0 - t2 / 80.0 * (1.0 - t2 / 168.0 * (1.0 - t2 / 288.0))));
  } else {
    const double theta = std::sqrt(theta_sq);
    cos_half = std::cos(0.5 * theta);
    sin_half_over_theta = std::sin(0.5 * theta) / theta;
  }
  return Quaterniond(cos_half, sin_half_over_theta * rotvec_rad.x(), sin_half_over_theta * rotvec_rad.y(),
                     sin_half_over_theta * rotvec_rad.z());
}

Vector3d log(const Quaterniond& q) {
  // q and -q are one rotation: take w ≥ 0 so the angle lies in [0, π].
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const double w = sign * q.w();
  const Vector3d v = sign * q.vec();
  const double s = v.norm();
  double angle_over_s = 0.0;  // θ / |v| with θ = 2·atan2(|v|, w)
  if (s < kSeriesAngleRad * w) {
    // atan(x)/x = 1 - x²/3 + x⁴/5 - x⁶/7 + x⁸/9 with x = s/w < 0.25.
    const double x2 = (s / w) * (s / w);
    angle_over_s = 2.0 / w * (1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 * (1.0 / 7.0 - x2 / 9.0))));
  } else {
    angle_over_s = 2.0 * std::atan2(s, w) / s;
  }
  return angle_over_s * v;
}

double angleBetween(const Quaterniond& a, const Quaterniond& b) {
  // |⟨a, b⟩| = cos(θ/2); clamp to acos's domain after rounding.
  const double dot = std::abs(a.normalized().dot(b.normalized()));
  return 2.0 * std::acos(std::min(1.0, dot));
}

Quaterniond fromTwoVectors(const Vector3d& from, const Vector3d& to) {
  return Quaterniond::FromTwoVectors(from, to).normalized();
}

Quaterniond canonical(const Quaterniond& q) {
  const Quaterniond n = q.normalized();
  return n.w() < 0.0 ? Quaterniond(-n.w(), -n.x(), -n.y(), -n.z()) : n;
}

double headingAboutUp(const Vector3d& v_world) {
  if (v_world.x() == 0.0 && v_world.y() == 0.0) return 0.0;
  return std::atan2(-v_world.x(), v_world.y());
}

double wrapAngle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * kPi);  // in [-π, π]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace armtracker::so3
