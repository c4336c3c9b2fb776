#include "armtracker/filter/robust_ukf.hpp"

#include <cmath>

#include "armtracker/conventions.hpp"
#include "armtracker/filter/initialization.hpp"
#include "armtracker/filter/param_checks.hpp"
#include "robust_ukf_linear_correction.hpp"
#include "armtracker/math/so3.hpp"

namespace armtracker {

using ukf::Mat;
using ukf::Vec;

void RobustUkfParams::validate() const {
  requireInRange("unscented.alpha", unscented.alpha, 0.0, 1.0, true);
  requireInRange("unscented.beta", unscented.beta, 0.0, 1e3);
  requireInRange("unscented.kappa", unscented.kappa, -6.0, 1e3, true);
  requirePositive("gyro_noise_rad_per_sqrt_s", gyro_noise_rad_per_sqrt_s);
  requireInRange("gyro_rate_noise_gain", gyro_rate_noise_gain, 0.0, 1.0);
  requirePositive("bias_walk_rad_s_per_sqrt_s", bias_walk_rad_s_per_sqrt_s);
  requirePositive("initial_attitude_std_rad", initial_attitude_std_rad);
  requirePositive("initial_bias_std_rad_s", initial_bias_std_rad_s);
  requireInRange("accel_lowpass_s", accel_lowpass_s, 0.0, 60.0);
  requirePositive("accel_direction_noise", accel_direction_noise);
  requireInRange("accel_norm_noise_gain", accel_norm_noise_gain, 0.0, 1e3);
  requirePositive("mag_noise_ut", mag_noise_ut);
  requireInRange("mag_model_error_ut", mag_model_error_ut, 0.0, 100.0);
  requireInRange("mag_hard_iron_memory_s", mag_hard_iron_memory_s, 0.0, 1e6, true);
  requirePositive("mag_initial_hard_iron_std_ut", mag_initial_hard_iron_std_ut);
  requirePositive("mag_fit_max_residual", mag_fit_max_residual);
  requirePositive("mag_candidate_std_ut", mag_candidate_std_ut);
  requireInRange("mag_turn_window_s", mag_turn_window_s, 0.0, 10.0, true);
  requireInRange("mag_turn_nis_threshold", mag_turn_nis_threshold, 1.0, 1e6, true);
  requirePositive("mag_heading_noise_rad", mag_heading_noise_rad);
  requireInRange("mag_norm_threshold", mag_norm_threshold, 0.0, 1.0, true);
  requireInRange("mag_dip_threshold_rad", mag_dip_threshold_rad, 0.0, kPi / 2, true);
  requireInRange("mag_test_lowpass_s", mag_test_lowpass_s, 0.0, 10.0);
  requireInRange("mag_settle_s", mag_settle_s, 0.0, 60.0);
  requireInRange("mag_new_field_s", mag_new_field_s, 0.0, 1e6);
  requireInRange("mag_new_field_min_rate_rad_s", mag_new_field_min_rate_rad_s, 0.0, 100.0);
  requirePositive("mag_nis_gate", mag_nis_gate);
  requirePositive("rest_gyro_threshold_rad_s", rest_gyro_threshold_rad_s);
  requirePositive("rest_accel_threshold_mps2", rest_accel_threshold_mps2);
  requireInRange("rest_min_duration_s", rest_min_duration_s, 0.0, 1e6);
  requirePositive("rest_lowpass_s", rest_lowpass_s);
  requirePositive("rest_bias_noise_rad_s", rest_bias_noise_rad_s);
  requireInRange("divergence_window_s", divergence_window_s, 0.0, 60.0, true);
  requireInRange("divergence_nis_ratio", divergence_nis_ratio, 1.0, 1e6, true);
  requireInRange("divergence_hold_s", divergence_hold_s, 0.0, 1e6, true);
}

RobustUkfModel::State RobustUkfModel::retract(const State& x, const Vec<6>& delta) {
  return {so3::exp(delta.head<3>()) * x.q_world_from_sensor, x.gyro_bias_sensor_rad_s + delta.tail<3>()};
}

Vec<6> RobustUkfModel::localCoordinates(const State& x, const State& y) {
  Vec<6> d;
  d << so3::localCoordinatesLeft(x.q_world_from_sensor, y.q_world_from_sensor),
      y.gyro_bias_sensor_rad_s - x.gyro_bias_sensor_rad_s;
  return d;
}

RobustUkf::RobustUkf(const RobustUkfParams& params) : params_(params) {
  params_.validate();
  attitude_weights_ = ukf::SigmaWeights<3>::make(params_.unscented);
  reset();
}

void RobustUkf::reset() {
  state_ = RobustUkfState{};
  state_.clock = SampleClock(params_.clock);
  diagnostics_ = RobustUkfDiagnostics{};
}

void RobustUkf::repairCovariance() {
  state_.covariance.setZero();
  state_.covariance.diagonal().head<3>().setConstant(params_.initial_attitude_std_rad * params_.initial_attitude_std_rad);
  state_.covariance.diagonal().tail<3>().setConstant(params_.initial_bias_std_rad_s * params_.initial_bias_std_rad_s);
  ++state_.covariance_repairs;
  diagnostics_.covariance_repaired = true;
}

void RobustUkf::initialize(const ImuSample& sample) {
  const auto q0 = orientationFromAccMag(sample.accel_sensor_mps2, sample.mag_sensor_ut);
  if (!q0) return;
  state_.x.q_world_from_sensor = *q0;
  state_.x.gyro_bias_sensor_rad_s.setZero();
  repairCovariance();
  state_.covariance_repairs = 0;
  diagnostics_.covariance_repaired = false;
  // T-pose: report in G, the IMU frame now (paper Fig. 1); the filter itself keeps working
  // in ENU, where "up" and "north" give the accelerometer and heading updates their meaning.
  state_.q_output_from_world =
      params_.init_mode == InitMode::kTPose ? q0->conjugate() : Eigen::Quaterniond::Identity();
  state_.q_inertial_from_sensor = *q0;
  state_.gravity_norm_mps2 = sample.accel_sensor_mps2.norm();
  initializeMagModel(sample.mag_sensor_ut);
  state_.rest_gyro_lp_rad_s = sample.gyro_sensor_rad_s;
  state_.rest_accel_lp_mps2 = sample.accel_sensor_mps2;
  state_.initialized = true;
}

void RobustUkf::predict(const Eigen::Vector3d& gyro_sensor_rad_s, double dt_s) {
  // Strapdown: q ← q ⊗ exp((ω − b) Δt), b ← b. In the left (world-frame) chart an attitude
  // offset passes through unchanged, exp(δθ) ⊗ q ⊗ Δ = exp(δθ) ⊗ (q ⊗ Δ), so the process is
  // nonlinear only in the bias: δθ' = δθ + g(δb) (to second order in the Baker–Campbell–
  // Hausdorff sense). The unscented transform therefore runs on the bias marginal — 7 sigma
  // points instead of 13 — and the attitude part is exact linear algebra: with the
  // regression δθ = A δb + ε, A = P_θb P_bb⁻¹, ε independent of δb, and h(δb) = A δb + g(δb),
  //   P'_θθ = P_θθ − A P_bθ + cov(h),  P'_θb = cov(h, δb),  P'_bb = P_bb,
  // which reproduces the full transform (a test compares them) at about half the cost.
  const Mat<6, 6>& P = state_.covariance;
  const Mat<3, 3> P_bb = P.bottomRightCorner<3, 3>();
  Mat<3, 6> offsets;
  if (!ukf::sigmaOffsets<3>(P_bb, attitude_weights_.spread, offsets)) {
    repairCovariance();
    return;
  }
  const Eigen::Quaterniond& q = state_.x.q_world_from_sensor;
  const Eigen::Vector3d rate_rad_s = gyro_sensor_rad_s - state_.x.gyro_bias_sensor_rad_s;
  const Eigen::Quaterniond increment = so3::exp(rate_rad_s * dt_s);
  const Eigen::Quaterniond q_next = q * increment;
  const Mat<3, 3> A = P.topRightCorner<3, 3>() * P_bb.inverse();
  const auto& w = attitude_weights_;
  // g = log(q Δᵢ Δ₀* q*) = R(q) log(Δᵢ Δ₀*): the increments compare in the sensor frame.
  const Eigen::Matrix3d r_world_from_sensor = q.toRotationMatrix();
  const Eigen::Quaterniond increment_inverse = increment.conjugate();
  std::array<Eigen::Vector3d, 6> h;
  Eigen::Vector3d g_mean = Eigen::Vector3d::Zero();  // the central point has g = 0
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d d_bias = offsets.col(i);
    const Eigen::Vector3d g =
        r_world_from_sensor * so3::log(so3::exp((rate_rad_s - d_bias) * dt_s) * increment_inverse);
    g_mean += w.other * g;
    h[i] = A * d_bias + g;
  }
  // Mean of h: A δb averages to zero over the symmetric points, so it is the mean of g.
  Mat<3, 3> cov_h = w.cov0 * g_mean * g_mean.transpose();
  Mat<3, 3> cross_hb = Mat<3, 3>::Zero();
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d dh = h[i] - g_mean;
    cov_h.noalias() += w.other * dh * dh.transpose();
    cross_hb.noalias() += w.other * dh * offsets.col(i).transpose();
  }
  Mat<6, 6> P_next;
  P_next.topLeftCorner<3, 3>() = P.topLeftCorner<3, 3>() - A * P.bottomLeftCorner<3, 3>() + cov_h;
  P_next.topRightCorner<3, 3>() = cross_hb;
  P_next.bottomLeftCorner<3, 3>() = cross_hb.transpose();
  P_next.bottomRightCorner<3, 3>() = P_bb;
  // Process noise. Isotropic gyro noise in the sensor frame is isotropic in the world frame.
  // The rate-proportional part goes on the tilt axes only: there gravity corrects it
  // quickly; about the vertical it would hand the (less trustworthy) field a faster gain.
  const double scale_noise = params_.gyro_rate_noise_gain * rate_rad_s.norm();
  const double gyro_var = params_.gyro_noise_rad_per_sqrt_s * params_.gyro_noise_rad_per_sqrt_s * dt_s;
  P_next.diagonal().head<3>().array() += gyro_var;
  P_next.diagonal().head<2>().array() += scale_noise * scale_noise * dt_s;
  P_next.diagonal().tail<3>().array() += params_.bias_walk_rad_s_per_sqrt_s * params_.bias_walk_rad_s_per_sqrt_s * dt_s;
  ukf::symmetrize<6>(P_next);
  state_.x.q_world_from_sensor = so3::retractLeft(q_next, g_mean);
  state_.covariance = P_next;
  state_.q_inertial_from_sensor = (state_.q_inertial_from_sensor * increment).normalized();
}

void RobustUkf::correctAccel(const Eigen::Vector3d& accel_sensor_mps2, double dt_s) {
  Eigen::Vector3d gravity_sensor = accel_sensor_mps2;
  if (params_.accel_lowpass_s > 0.0) {
    auto& lowpass = state_.accel_inertial_lp;
    const Eigen::Vector3d accel_inertial_mps2 = state_.q_inertial_from_sensor * accel_sensor_mps2;
    // Coefficients follow the sample rate (set at the first step, renewed if it drifts by 5%).
    const double period_s = state_.clock.periodEstimate_s();
    if (lowpass.samplePeriod_s() == 0.0 || std::abs(period_s - lowpass.samplePeriod_s()) > 0.05 * lowpass.samplePeriod_s()) {
      const Eigen::Vector3d current = lowpass.samplePeriod_s() == 0.0 ? accel_inertial_mps2 : lowpass.output();
      lowpass.setTimeConstant(params_.accel_lowpass_s, lowpass.samplePeriod_s() == 0.0 ? dt_s : period_s);
      lowpass.resetTo(current);
    }
    gravity_sensor = state_.q_inertial_from_sensor.conjugate() * lowpass.step(accel_inertial_mps2);
  }
  const double norm = gravity_sensor.norm();
  if (!(norm > 0.0)) return;
  const double relative_norm_error = std::abs(norm - state_.gravity_norm_mps2) / state_.gravity_norm_mps2;
  const double std_dir = params_.accel_direction_noise + params_.accel_norm_noise_gain * relative_norm_error;
  const Vec<3> z = gravity_sensor / norm;
  const Mat<3, 3> R = Mat<3, 3>::Identity() * (std_dir * std_dir);
  const auto up_in_sensor = [](const RobustUkfModel::State& x) -> Vec<3> {
    return x.q_world_from_sensor.conjugate() * Eigen::Vector3d::UnitZ();
  };
  // Gravity's direction depends on the attitude alone: the transform runs on its marginal.
  const auto innovation =
      ukf::innovateMarginal<RobustUkfModel, 3, 3>(state_.x, state_.covariance, attitude_weights_, up_in_sensor, z, R);
  if (!innovation.valid) return;
  ukf::applyCorrection<RobustUkfModel, 3>(state_.x, state_.covariance, innovation);
  diagnostics_.accel_nis = innovation.nis;
  diagnostics_.accel_used = true;
}

void RobustUkf::correctRest(const Eigen::Vector3d& gyro_sensor_rad_s, const Eigen::Vector3d& accel_sensor_mps2,
                            double dt_s) {
  const double k = firstOrderLowpassGain(dt_s, params_.rest_lowpass_s);
  state_.rest_gyro_lp_rad_s += k * (gyro_sensor_rad_s - state_.rest_gyro_lp_rad_s);
  state_.rest_accel_lp_mps2 += k * (accel_sensor_mps2 - state_.rest_accel_lp_mps2);
  const double th_gyro = params_.rest_gyro_threshold_rad_s;
  const double th_accel = params_.rest_accel_threshold_mps2;
  const bool steady = (gyro_sensor_rad_s - state_.rest_gyro_lp_rad_s).squaredNorm() < th_gyro * th_gyro &&
                      state_.rest_gyro_lp_rad_s.squaredNorm() < th_gyro * th_gyro &&
                      (accel_sensor_mps2 - state_.rest_accel_lp_mps2).squaredNorm() < th_accel * th_accel;
  state_.rest_s = steady ? state_.rest_s + dt_s : 0.0;
  if (state_.rest_s < params_.rest_min_duration_s) return;
  diagnostics_.at_rest = true;
  // At rest the true rate is zero, so the low-passed gyro reads the bias: z = b + noise.
  Mat<3, 6> H = Mat<3, 6>::Zero();
  H.rightCols<3>().setIdentity();
  const Vec<3> residual = state_.rest_gyro_lp_rad_s - state_.x.gyro_bias_sensor_rad_s;
  const Mat<3, 3> R = Mat<3, 3>::Identity() * (params_.rest_bias_noise_rad_s * params_.rest_bias_noise_rad_s);
  bool accepted = false;
  robust_ukf_detail::linearCorrection<3>(state_.x, state_.covariance, H, residual, R, Mat<6, 6>::Identity(), 1e300, &accepted);
}

void RobustUkf::update(const ImuSample& sample) {
  diagnostics_ = RobustUkfDiagnostics{};
  const auto [valid, step] = admitSample(sample, params_.limits, state_.clock, state_.rejections);

  if (!state_.initialized) {
    if (valid.gyro_ok && valid.accel_ok && valid.mag_ok) initialize(sample);
    return;
  }
  if (step.dt_s <= 0.0) return;
  if (state_.reinit_pending && valid.gyro_ok && valid.accel_ok && valid.mag_ok) {
    reinitialiseAfterDivergence(sample);
    return;
  }
  if (valid.gyro_ok) {
    predict(sample.gyro_sensor_rad_s, step.dt_s);
    if (step.gap_s > 0.0) {
      // The dropout itself: no rate to integrate, only uncertainty to add.
      state_.covariance.diagonal().head<3>().array() +=
          params_.gyro_noise_rad_per_sqrt_s * params_.gyro_noise_rad_per_sqrt_s * step.gap_s;
    }
  }
  if (valid.accel_ok) correctAccel(sample.accel_sensor_mps2, step.dt_s);
  if (!valid.mag_ok) diagnostics_.mag_trust = MagTrust::kNoReading;
  if (valid.mag_ok) correctMag(sample.mag_sensor_ut, valid.gyro_ok ? sample.gyro_sensor_rad_s : Eigen::Vector3d::Zero(), step.dt_s);
  if (valid.gyro_ok && valid.accel_ok) correctRest(sample.gyro_sensor_rad_s, sample.accel_sensor_mps2, step.dt_s);
  monitorDivergence(step.dt_s);
}

}  // namespace armtracker
