#pragma once
// Rotations as unit quaternions, and the exponential chart of SO(3) that the filters use as
// their tangent space (a rotation vector: axis · angle, rad).
#include <Eigen/Core>
#include <cmath>
#include <Eigen/Geometry>

namespace armtracker::so3 {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// exp uses its series below this angle (first dropped term θ¹⁰/(2¹⁰·10!) < 3e-16 there), log
// below this ratio |v|/w = tan(θ/2) (first dropped term x¹⁰/11 < 1e-18 there). The sigma-point
// offsets and most per-sample increments fall below both.
inline constexpr double kExpSeriesAngleRad = 0.25;
inline constexpr double kLogSeriesRatio = 0.02;

// exp: rotation vector (rad) → unit quaternion, w ≥ 0 for |rotvec| ≤ π. Small angles use a
// Taylor series (no trig): the per-sample gyro increments and sigma-point offsets are small.
// Inline: the filters call it for every sigma point.
inline Quaterniond exp(const Vector3d& rotvec_rad) {
  const double t2 = rotvec_rad.squaredNorm();
  double cos_half = 0.0;
  double sin_half_over_theta = 0.0;
  if (t2 < kExpSeriesAngleRad * kExpSeriesAngleRad) {
    // cos(θ/2) and sin(θ/2)/θ to θ⁸.
    cos_half = 1.0 - t2 / 8.0 * (1.0 - t2 / 48.0 * (1.0 - t2 / 120.0 * (1.0 - t2 / 224.0)));
    sin_half_over_theta = 0.5 * (1.0 - t2 / 24.0 * (1.0 - t2 / 80.0 * (1.0 - t2 / 168.0 * (1.0 - t2 / 288.0))));
  } else {
    const double theta = std::sqrt(t2);
    cos_half = std::cos(0.5 * theta);
    sin_half_over_theta = std::sin(0.5 * theta) / theta;
  }
  return Quaterniond(cos_half, sin_half_over_theta * rotvec_rad.x(), sin_half_over_theta * rotvec_rad.y(),
                     sin_half_over_theta * rotvec_rad.z());
}

// log: unit quaternion → rotation vector in [0, π] (q and -q give the same result).
inline Vector3d log(const Quaterniond& q) {
  // q and -q are one rotation: take w ≥ 0 so the angle lies in [0, π].
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const double w = sign * q.w();
  const Vector3d v = sign * q.vec();
  const double s2 = v.squaredNorm();
  double angle_over_s = 0.0;  // θ / |v| with θ = 2·atan2(|v|, w)
  if (s2 < kLogSeriesRatio * kLogSeriesRatio * w * w) {
    // atan(x)/x = 1 - x²/3 + x⁴/5 - x⁶/7 + x⁸/9 with x = |v|/w < 0.02.
    const double x2 = s2 / (w * w);
    angle_over_s = 2.0 / w * (1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 * (1.0 / 7.0 - x2 / 9.0))));
  } else {
    const double s = std::sqrt(s2);
    angle_over_s = 2.0 * std::atan2(s, w) / s;
  }
  return angle_over_s * v;
}

// Geodesic angle between two rotations, rad, in [0, π]; sign-invariant.
double angleBetween(const Quaterniond& a, const Quaterniond& b);

// Rotation that takes unit vector `from` onto unit vector `to` by the shortest arc.
Quaterniond fromTwoVectors(const Vector3d& from, const Vector3d& to);

// q with w ≥ 0 (the same rotation), and normalised.
Quaterniond canonical(const Quaterniond& q);

// Left (world-frame) perturbation: retract(q, δ) = exp(δ) ⊗ q, and its inverse
// localCoordinates(q, p) = log(p ⊗ q*), so localCoordinates(q, retract(q, δ)) = δ for |δ| < π.
inline Quaterniond retractLeft(const Quaterniond& q, const Vector3d& delta_rad) {
  return (exp(delta_rad) * q).normalized();
}
inline Vector3d localCoordinatesLeft(const Quaterniond& q, const Quaterniond& p) {
  return log(p * q.conjugate());
}

// The angle ψ of a right-handed rotation about +z (up) that takes north (+y) onto the
// horizontal part of v: Rz(ψ)·(0, 1, 0) = (-sin ψ, cos ψ, 0), so ψ = atan2(-v_x, v_y).
// In (-π, π]; 0 for a vector with no horizontal part.
double headingAboutUp(const Vector3d& v_world);

// Wrap an angle to (-π, π].
double wrapAngle(double angle_rad);

}  // namespace armtracker::so3
