#pragma once
// Rotations as unit quaternions, and the exponential chart of SO(3) that the filters use as
// their tangent space (a rotation vector: axis · angle, rad).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace armtracker::so3 {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// exp: rotation vector (rad) → unit quaternion, w ≥ 0 for |rotvec| ≤ π. Small angles use a
// Taylor series (no trig): the per-sample gyro increments and sigma-point offsets are small.
Quaterniond exp(const Vector3d& rotvec_rad);

// log: unit quaternion → rotation vector in [0, π] (q and -q give the same result).
Vector3d log(const Quaterniond& q);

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
