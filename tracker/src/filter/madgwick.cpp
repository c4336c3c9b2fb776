#include "armtracker/filter/madgwick.hpp"

#include "armtracker/filter/initialization.hpp"
#include "armtracker/filter/param_checks.hpp"

namespace armtracker {

void MadgwickParams::validate() const { requireInRange("beta_rad_s", beta_rad_s, 0.0, 100.0); }

MadgwickFilter::MadgwickFilter(const MadgwickParams& params) : params_(params) {
  params_.validate();
  reset();
}

void MadgwickFilter::reset() {
  state_ = MadgwickState{};
  state_.clock = SampleClock(params_.clock);
}

Eigen::Vector4d MadgwickFilter::objectiveGradient(const Eigen::Quaterniond& q, const Eigen::Vector3d* world_dirs,
                                                  const Eigen::Vector3d* sensor_dirs, int count) {
  // For f = R(q)ᵀd − s with v = R(q)ᵀd: moving q along q ⊗ (0, e_k) changes f by 2 v × e_k,
  // and along q itself by 2v (f is quadratic in q). So Jᵀf = 2 q ⊗ (vᵀf, f × v): the same
  // vector as the expanded Jacobian products of Madgwick's eqs. (20)–(34), in any world frame.
  double radial = 0.0;
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d v = q.conjugate() * world_dirs[i];
    const Eigen::Vector3d f = v - sensor_dirs[i];
    radial += v.dot(f);
    tangent += f.cross(v);
  }
  const Eigen::Quaterniond g = q * Eigen::Quaterniond(radial, tangent.x(), tangent.y(), tangent.z());
  return 2.0 * Eigen::Vector4d(g.w(), g.x(), g.y(), g.z());
}

void MadgwickFilter::update(const ImuSample& sample) {
  const auto [valid, step] = admitSample(sample, params_.limits, state_.clock, state_.rejections);

  if (!state_.initialized) {
    if (!(valid.accel_ok && valid.mag_ok)) return;
    const auto q0 = orientationFromAccMag(sample.accel_sensor_mps2, sample.mag_sensor_ut);
    if (!q0) return;
    state_.q_world_from_sensor = *q0;
    state_.initialized = true;
    return;
  }
  if (!valid.gyro_ok || step.dt_s <= 0.0) return;

  const Eigen::Quaterniond& q = state_.q_world_from_sensor;
  const Eigen::Vector3d& w = sample.gyro_sensor_rad_s;
  const Eigen::Quaterniond q_dot_gyro = q * Eigen::Quaterniond(0.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z());
  Eigen::Vector4d q_dot(q_dot_gyro.w(), q_dot_gyro.x(), q_dot_gyro.y(), q_dot_gyro.z());

  Eigen::Vector3d world_dirs[2];
  Eigen::Vector3d sensor_dirs[2];
  int count = 0;
  if (valid.accel_ok) {
    world_dirs[count] = Eigen::Vector3d::UnitZ();
    sensor_dirs[count++] = sample.accel_sensor_mps2.normalized();
    if (valid.mag_ok) {
      // Distortion compensation (his eqs. 45–46): the measured field turned into the world
      // frame, with its horizontal part put on north.
      const Eigen::Vector3d m = sample.mag_sensor_ut.normalized();
      const Eigen::Vector3d h = q * m;
      world_dirs[count] = Eigen::Vector3d(0.0, h.head<2>().norm(), h.z());
      sensor_dirs[count++] = m;
    }
  }
  if (count > 0) {
    const Eigen::Vector4d gradient = objectiveGradient(q, world_dirs, sensor_dirs, count);
    const double norm = gradient.norm();
    if (norm > 0.0) q_dot -= params_.beta_rad_s * gradient / norm;
  }
  const Eigen::Vector4d q_next = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()) + q_dot * step.dt_s;
  state_.q_world_from_sensor = Eigen::Quaterniond(q_next(0), q_next(1), q_next(2), q_next(3)).normalized();
}

}  // namespace armtracker
