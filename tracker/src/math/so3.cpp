#include "armtracker/math/so3.hpp"

#include <algorithm>
#include <cmath>

#include "armtracker/conventions.hpp"

namespace armtracker::so3 {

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
