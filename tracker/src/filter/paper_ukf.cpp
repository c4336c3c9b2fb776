#include "armtracker/filter/paper_ukf.hpp"

#include "armtracker/filter/initialization.hpp"
#include "armtracker/filter/param_checks.hpp"
#include "armtracker/math/so3.hpp"

namespace armtracker {

using ukf::Mat;
using ukf::Vec;

void PaperUkfParams::validate() const {
  requireInRange("unscented.alpha", unscented.alpha, 0.0, 1.0, true);
  requireInRange("unscented.beta", unscented.beta, 0.0, 1e3);
  requireInRange("unscented.kappa", unscented.kappa, -6.0, 1e3, true);
  requirePositive("attitude_noise_rad_per_sqrt_s", attitude_noise_rad_per_sqrt_s);
  requirePositive("rate_noise_rad_s_per_sqrt_s", rate_noise_rad_s_per_sqrt_s);
  requirePositive("gyro_noise_rad_s", gyro_noise_rad_s);
  requirePositive("accel_noise_mps2", accel_noise_mps2);
  requirePositive("mag_noise_ut", mag_noise_ut);
  requirePositive("initial_attitude_std_rad", initial_attitude_std_rad);
  requirePositive("initial_rate_std_rad_s", initial_rate_std_rad_s);
}

PaperUkfModel::State PaperUkfModel::retract(const State& x, const Vec<6>& delta) {
  return {so3::exp(delta.head<3>()) * x.q_world_from_sensor, x.rate_sensor_rad_s + delta.tail<3>()};
}

Vec<6> PaperUkfModel::localCoordinates(const State& x, const State& y) {
  Vec<6> d;
  d << so3::localCoordinatesLeft(x.q_world_from_sensor, y.q_world_from_sensor), y.rate_sensor_rad_s - x.rate_sensor_rad_s;
  return d;
}

PaperUkf::PaperUkf(const PaperUkfParams& params) : params_(params) {
  params_.validate();
  weights_ = ukf::SigmaWeights<6>::make(params_.unscented);
  reset();
}

void PaperUkf::reset() {
  state_ = PaperUkfState{};
  state_.clock = SampleClock(params_.clock);
  diagnostics_ = PaperUkfDiagnostics{};
}

void PaperUkf::initialize(const ImuSample& sample) {
  // Paper, Section II.B: with the T-pose, G is the IMU frame at the start (q_u0 = identity)
  // and g0, b0 are the readings there; otherwise an absolute ENU frame from acc + mag.
  if (params_.init_mode == InitMode::kTPose) {
    state_.x.q_world_from_sensor = Eigen::Quaterniond::Identity();
    state_.gravity_world_mps2 = sample.accel_sensor_mps2;
    state_.field_world = sample.mag_sensor_ut;
  } else {
    const auto q0 = orientationFromAccMag(sample.accel_sensor_mps2, sample.mag_sensor_ut);
    if (!q0) return;
    state_.x.q_world_from_sensor = *q0;
    state_.gravity_world_mps2 = {0.0, 0.0, sample.accel_sensor_mps2.norm()};
    state_.field_world = referenceFieldEnu(*q0, sample.mag_sensor_ut);
  }
  state_.x.rate_sensor_rad_s = sample.gyro_sensor_rad_s;
  state_.covariance.setZero();
  state_.covariance.diagonal().head<3>().setConstant(params_.initial_attitude_std_rad * params_.initial_attitude_std_rad);
  state_.covariance.diagonal().tail<3>().setConstant(params_.initial_rate_std_rad_s * params_.initial_rate_std_rad_s);
  state_.initialized = true;
}

void PaperUkf::predict(double dt_s) {
  // Eq. (3): the attitude turns by ω Δt (sensor side, see the header); ω is constant.
  const auto process = [dt_s](const PaperUkfModel::State& x) {
    return PaperUkfModel::State{x.q_world_from_sensor * so3::exp(x.rate_sensor_rad_s * dt_s),
                                x.rate_sensor_rad_s};
  };
  Mat<6, 6> q = Mat<6, 6>::Zero();
  q.diagonal().head<3>().setConstant(params_.attitude_noise_rad_per_sqrt_s * params_.attitude_noise_rad_per_sqrt_s * dt_s);
  q.diagonal().tail<3>().setConstant(params_.rate_noise_rad_s_per_sqrt_s * params_.rate_noise_rad_s_per_sqrt_s * dt_s);
  if (!ukf::predict<PaperUkfModel>(state_.x, state_.covariance, weights_, process, q)) {
    // Not positive definite: a numerical failure. Restart the uncertainty, keep the estimate.
    state_.covariance.setZero();
    state_.covariance.diagonal().head<3>().setConstant(params_.initial_attitude_std_rad * params_.initial_attitude_std_rad);
    state_.covariance.diagonal().tail<3>().setConstant(params_.initial_rate_std_rad_s * params_.initial_rate_std_rad_s);
    ++state_.covariance_repairs;
    diagnostics_.covariance_repaired = true;
  }
}

template <int M, class Measure>
void PaperUkf::correct(Measure&& h, const Vec<M>& z, const Vec<M>& noise_std) {
  const Mat<M, M> r = noise_std.cwiseAbs2().asDiagonal();
  const auto innovation = ukf::innovate<PaperUkfModel, M>(state_.x, state_.covariance, weights_, h, z, r);
  if (!innovation.valid) return;
  ukf::applyCorrection<PaperUkfModel, M>(state_.x, state_.covariance, innovation);
  diagnostics_.measured_rows = M;
  diagnostics_.nis = innovation.nis;
}

void PaperUkf::update(const ImuSample& sample) {
  diagnostics_ = PaperUkfDiagnostics{};
  const auto [valid, step] = admitSample(sample, params_.limits, state_.clock, state_.rejections);

  if (!state_.initialized) {
    if (valid.gyro_ok && valid.accel_ok && valid.mag_ok) initialize(sample);
    return;
  }
  if (step.dt_s > 0.0) predict(step.dt_s + step.gap_s);

  // Eq. (4): z = [ω, q* ⊗ g0 ⊗ q, q* ⊗ b0 ⊗ q], using the rows whose sensor is usable.
  const Eigen::Vector3d g0 = state_.gravity_world_mps2;
  const Eigen::Vector3d b0 = state_.field_world;
  const auto gyro = [](const PaperUkfModel::State& x) -> Vec<3> { return x.rate_sensor_rad_s; };
  const auto accel = [g0](const PaperUkfModel::State& x) -> Vec<3> { return x.q_world_from_sensor.conjugate() * g0; };
  const auto mag = [b0](const PaperUkfModel::State& x) -> Vec<3> { return x.q_world_from_sensor.conjugate() * b0; };
  const Vec<3> gyro_std = Vec<3>::Constant(params_.gyro_noise_rad_s);
  const Vec<3> accel_std = Vec<3>::Constant(params_.accel_noise_mps2);
  const Vec<3> mag_std = Vec<3>::Constant(params_.mag_noise_ut);
  const auto stack = [](const auto&... parts) {
    Vec<3 * sizeof...(parts)> out;
    int row = 0;
    ((out.template segment<3>(row) = parts, row += 3), ...);
    return out;
  };
  const auto stacked = [&stack](const auto&... functions) {
    return [&stack, &functions...](const PaperUkfModel::State& x) { return stack(functions(x)...); };
  };
  const auto& g = sample.gyro_sensor_rad_s;
  const auto& a = sample.accel_sensor_mps2;
  const auto& m = sample.mag_sensor_ut;
  const int mask = (valid.gyro_ok ? 1 : 0) | (valid.accel_ok ? 2 : 0) | (valid.mag_ok ? 4 : 0);
  switch (mask) {
    case 7: correct<9>(stacked(gyro, accel, mag), stack(g, a, m), stack(gyro_std, accel_std, mag_std)); break;
    case 3: correct<6>(stacked(gyro, accel), stack(g, a), stack(gyro_std, accel_std)); break;
    case 5: correct<6>(stacked(gyro, mag), stack(g, m), stack(gyro_std, mag_std)); break;
    case 6: correct<6>(stacked(accel, mag), stack(a, m), stack(accel_std, mag_std)); break;
    case 1: correct<3>(gyro, g, gyro_std); break;
    case 2: correct<3>(accel, a, accel_std); break;
    case 4: correct<3>(mag, m, mag_std); break;
    default: break;
  }
}

}  // namespace armtracker
