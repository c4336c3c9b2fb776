#include "armtracker/filter/robust_ukf.hpp"

#include <cmath>

#include "armtracker/conventions.hpp"
#include "armtracker/filter/initialization.hpp"
#include "armtracker/filter/param_checks.hpp"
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

namespace {

// First-order low-pass step for a sample period dt and time constant tau (exact for any dt).
double lowpassGain(double dt_s, double tau_s) { return dt_s / (tau_s + dt_s); }

// Field dip below the horizontal, rad, of a world-frame field.
double dipOf(const Eigen::Vector3d& field_world) {
  return std::atan2(-field_world.z(), field_world.head<2>().norm());
}

// A linear correction with measurement matrix H, residual ν and noise R, whose optimal gain
// is projected by G: K = G K_opt (a Schmidt "consider" update when G removes directions of
// the state this measurement must not move). The covariance uses
// P' = P − K H P − P Hᵀ Kᵀ + K S Kᵀ, which equals the Joseph form for any gain, so it stays
// right for the suboptimal one. Returns the NIS; applies nothing if NIS > nis_gate.
template <int M>
double linearCorrection(RobustUkfModel::State& x, Mat<6, 6>& P, const Mat<M, 6>& H, const Vec<M>& residual,
                        const Mat<M, M>& R, const Mat<6, 6>& G, double nis_gate, bool* accepted) {
  *accepted = false;
  const Mat<6, M> PHt = P * H.transpose();
  const Mat<M, M> S = H * PHt + R;
  if (!ukf::isPositiveDefinite<M>(S)) return 0.0;
  const Mat<M, M> S_inverse = S.inverse();
  const double nis = residual.dot(S_inverse * residual);
  if (nis > nis_gate) return nis;
  const Mat<6, M> K = G * (PHt * S_inverse);
  x = RobustUkfModel::normalize(RobustUkfModel::retract(x, K * residual));
  const Mat<6, M> KS = K * S;
  P.noalias() -= K * PHt.transpose();
  P.noalias() -= PHt * K.transpose();
  P.noalias() += KS * K.transpose();  // symmetric up to rounding; predict re-symmetrizes
  *accepted = true;
  return nis;
}

}  // namespace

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
  const Eigen::Vector3d field_world = *q0 * sample.mag_sensor_ut;
  state_.mag_consistent_s = params_.mag_settle_s;
  state_.mag_norm_ref = field_world.norm();
  state_.mag_dip_ref_rad = dipOf(field_world);
  state_.mag_norm_lp = state_.mag_norm_ref;
  state_.mag_dip_lp_rad = state_.mag_dip_ref_rad;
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

void RobustUkf::correctMag(const Eigen::Vector3d& mag_sensor, const Eigen::Vector3d& gyro_sensor_rad_s, double dt_s) {
  const Eigen::Vector3d field_world = state_.x.q_world_from_sensor * mag_sensor;
  const double k_test = lowpassGain(dt_s, params_.mag_test_lowpass_s);
  state_.mag_norm_lp += k_test * (field_world.norm() - state_.mag_norm_lp);
  state_.mag_dip_lp_rad += k_test * (dipOf(field_world) - state_.mag_dip_lp_rad);
  const double norm = state_.mag_norm_lp;
  const double dip_rad = state_.mag_dip_lp_rad;
  const auto consistent = [this](double n, double d, double ref_n, double ref_d) {
    return std::abs(n - ref_n) <= params_.mag_norm_threshold * ref_n && std::abs(d - ref_d) <= params_.mag_dip_threshold_rad;
  };
  if (!consistent(norm, dip_rad, state_.mag_norm_ref, state_.mag_dip_ref_rad)) {
    // Disturbed, or a new environment: follow a candidate field and adopt it once it has
    // stayed self-consistent through enough motion to show it is homogeneous.
    if (state_.mag_candidate_s > 0.0 &&
        consistent(norm, dip_rad, state_.mag_candidate_norm, state_.mag_candidate_dip_rad)) {
      if ((gyro_sensor_rad_s - state_.x.gyro_bias_sensor_rad_s).norm() >= params_.mag_new_field_min_rate_rad_s) {
        state_.mag_candidate_s += dt_s;
      }
      const double k = lowpassGain(dt_s, 1.0);
      state_.mag_candidate_norm += k * (norm - state_.mag_candidate_norm);
      state_.mag_candidate_dip_rad += k * (dip_rad - state_.mag_candidate_dip_rad);
    } else {
      state_.mag_candidate_norm = norm;
      state_.mag_candidate_dip_rad = dip_rad;
      state_.mag_candidate_s = 1e-9;
    }
    if (state_.mag_candidate_s < params_.mag_new_field_s) {
      state_.mag_consistent_s = 0.0;
      ++state_.mag_disturbed;
      diagnostics_.mag_trust = std::abs(norm - state_.mag_norm_ref) > params_.mag_norm_threshold * state_.mag_norm_ref
                                   ? MagTrust::kNormOff
                                   : MagTrust::kDipOff;
      return;
    }
    state_.mag_norm_ref = state_.mag_candidate_norm;
    state_.mag_dip_ref_rad = state_.mag_candidate_dip_rad;
    state_.mag_consistent_s = params_.mag_settle_s;
  }
  state_.mag_candidate_s = 0.0;
  state_.mag_consistent_s += dt_s;
  if (state_.mag_consistent_s < params_.mag_settle_s) {
    ++state_.mag_disturbed;
    diagnostics_.mag_trust = MagTrust::kSettling;
    return;
  }

  const double e = field_world.x();
  const double n = field_world.y();
  const double u = field_world.z();
  const double horizontal_sq = e * e + n * n;
  if (horizontal_sq < 1e-6 * field_world.squaredNorm()) return;
  // ψ = atan2(−e, n) is the heading of the field; north defines ψ_ref = 0. Under a world-frame
  // rotation δ: dψ = δz − (u/h²)(e δx + n δy). The tilt terms enter S only ("consider").
  Mat<1, 6> H = Mat<1, 6>::Zero();
  H(0, 0) = -u * e / horizontal_sq;
  H(0, 1) = -u * n / horizontal_sq;
  H(0, 2) = 1.0;
  Vec<1> residual;
  residual(0) = so3::wrapAngle(0.0 - so3::headingAboutUp(field_world));
  Mat<1, 1> R;
  R(0, 0) = params_.mag_heading_noise_rad * params_.mag_heading_noise_rad;
  // The field may turn the estimate about the vertical and correct the gyro bias along the
  // vertical (the component that heading drift reveals), nothing else: a disturbance that
  // slips through can then never tilt the inclination, not even later through the bias.
  const Eigen::Vector3d up_sensor = state_.x.q_world_from_sensor.conjugate() * Eigen::Vector3d::UnitZ();
  Mat<6, 6> G = Mat<6, 6>::Zero();
  G(2, 2) = 1.0;
  G.bottomRightCorner<3, 3>() = up_sensor * up_sensor.transpose();
  bool accepted = false;
  diagnostics_.mag_nis =
      linearCorrection<1>(state_.x, state_.covariance, H, residual, R, G, params_.mag_nis_gate, &accepted);
  diagnostics_.heading_innovation_rad = residual(0);
  diagnostics_.mag_used = accepted;
  diagnostics_.mag_trust = accepted ? MagTrust::kUsed : MagTrust::kGated;
  if (!accepted) ++state_.mag_disturbed;
}

void RobustUkf::correctRest(const Eigen::Vector3d& gyro_sensor_rad_s, const Eigen::Vector3d& accel_sensor_mps2,
                            double dt_s) {
  const double k = lowpassGain(dt_s, params_.rest_lowpass_s);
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
  linearCorrection<3>(state_.x, state_.covariance, H, residual, R, Mat<6, 6>::Identity(), 1e300, &accepted);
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
