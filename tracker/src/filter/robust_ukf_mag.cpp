// RobustUkf's magnetometer: the online hard iron, the turning test, a new field's adoption
// and the heading update (robust_ukf.hpp, RobustUkfParams "Magnetometer").
//
// The turning test. The earth's field is fixed in the world, and the frame I is the world as
// the bias-corrected gyro alone keeps it, so in I the (hard-iron-corrected) field is constant
// up to I's slow drift. A steel table that bends the field without changing its strength —
// invisible to a norm test — shows as the field in I moving away from its mean of the last
// quarter second. Its squared distance over what noise and the model's errors allow (the
// errors that turn with the sensor grow with how far it turned in the window) is χ²-like;
// low-passed over 50 ms it leaves its range within a fraction of a second of the onset. The
// allowance is learned from the trusted field (learnTurnNoise), so the test is as sharp as the
// sensor allows: the params are only its lenient starting point.
//
// The return test. While the field is distrusted, its last trusted value in I is kept; the
// field is back when, and only when, its heading agrees with that value's again, within what
// the gyro bias's uncertainty lets I drift since and what the unknown hard iron does over the
// turn since. Then the heading update, with the noise the field model gives it, corrects what
// the gyro accumulated meanwhile (its grown variance gives the gain), at once rather than by a
// slow drift back.
//
// A field that stays different (a magnet that stays, a new room) would be distrusted for
// good: once it has passed the turning test — consistent with the gyro — through
// mag_new_field_s of motion, it becomes the reference, at the heading the gyro kept (no jump).
//
// The online hard iron. ‖z − h‖ is the field's strength, the same in every orientation, so
// |z|² = 2 z·h + c with c = ‖B‖² − ‖h‖²: linear in θ = [h, c]. A recursive least-squares fit
// over the trusted readings, with forgetting and a prior of zero, learns the residual hard
// iron from the motion itself; its covariance says how well (a sensor that has not turned
// has told it nothing, and the prior then holds). With HeadingReference::kInitialHeading the
// reference's heading follows the estimate (adoptField's anchor), so refining h never turns
// the world away from the heading it had when the tracker fixed G from it.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "armtracker/filter/robust_ukf.hpp"
#include "armtracker/math/so3.hpp"
#include "robust_ukf_linear_correction.hpp"

namespace armtracker {

using ukf::Mat;
using ukf::Vec;

namespace {

double square(double v) { return v * v; }

// Field dip below the horizontal, rad, of a world-frame field.
double dipOf(const Eigen::Vector3d& field_world) { return std::atan2(-field_world.z(), field_world.head<2>().norm()); }

constexpr double kTurnStatLowpass_s = 0.05;
constexpr double kReferenceLowpass_s = 1.0;  // the trusted field in I, averaged
// Floors of the learned turning-test variances: quantisation, and what no model removes.
constexpr double kNoiseFloor_ut = 0.1;
constexpr double kModelErrorFloor_ut = 0.3;
constexpr double kPriorReadings = 100.0;

}  // namespace

void RobustUkf::initializeMagModel(const Eigen::Vector3d& mag_sensor_ut) {
  state_.mag_fit.reset();
  state_.mag_candidate_fit.reset();
  state_.mag_candidate_fit_s = 0.0;
  state_.mag_fit_countdown = 0;
  state_.mag_norm_initial_ut = mag_sensor_ut.norm();
  state_.mag_hard_iron_ut.setZero();
  state_.mag_hard_iron_covariance = Eigen::Matrix3d::Identity() * square(params_.mag_initial_hard_iron_std_ut);
  state_.mag_field_inertial_lp_ut = state_.q_inertial_from_sensor * mag_sensor_ut;
  state_.mag_field_inertial_ref_ut = state_.mag_field_inertial_lp_ut;
  state_.mag_turn_stat_lp = 1.0;
  state_.mag_distrusted_s = 0.0;
  state_.mag_candidate_s = 0.0;
  state_.mag_noise_var_ut2 = square(params_.mag_noise_ut);
  state_.mag_model_var_ut2 = square(params_.mag_model_error_ut);
  state_.mag_noise_information.setZero();
  state_.mag_noise_moment.setZero();
  adoptField(mag_sensor_ut);
}

void RobustUkf::adoptField(const Eigen::Vector3d& mag_sensor_ut) {
  // The reference is anchored to this reading at this attitude. When the hard iron is refined
  // later, the reference's heading follows it (anchorHeading): the world keeps the heading it
  // had here, so a frame fixed from the output early on (the T-pose's G) stays valid, rather
  // than turning by the heading error the unknown hard iron caused at the anchor.
  state_.mag_anchor_q_world_from_sensor = state_.x.q_world_from_sensor;
  state_.mag_anchor_sensor_ut = mag_sensor_ut;
  const Eigen::Vector3d field_world_ut = state_.x.q_world_from_sensor * (mag_sensor_ut - state_.mag_hard_iron_ut);
  state_.mag_heading_ref_rad = so3::headingAboutUp(field_world_ut);
  state_.mag_norm_ref = field_world_ut.norm();
  state_.mag_dip_ref_rad = dipOf(field_world_ut);
  state_.mag_norm_lp = state_.mag_norm_ref;
  state_.mag_dip_lp_rad = state_.mag_dip_ref_rad;
  state_.mag_field_inertial_ref_ut = state_.mag_field_inertial_lp_ut;
  state_.mag_ref_q_inertial_from_sensor = state_.q_inertial_from_sensor;
  state_.mag_consistent_s = params_.mag_settle_s;
}

void RobustUkf::correctMag(const Eigen::Vector3d& mag_sensor_ut, const Eigen::Vector3d& gyro_sensor_rad_s,
                           double dt_s) {
  const RobustUkfParams& p = params_;
  const Eigen::Vector3d corrected_sensor_ut = mag_sensor_ut - state_.mag_hard_iron_ut;
  const Eigen::Vector3d field_inertial_ut = state_.q_inertial_from_sensor * corrected_sensor_ut;
  const Eigen::Vector3d field_world_ut = state_.x.q_world_from_sensor * corrected_sensor_ut;
  const double rate_rad_s = (gyro_sensor_rad_s - state_.x.gyro_bias_sensor_rad_s).norm();

  // Turning test: the field in I against its recent mean.
  const double turned_rad = std::min(1.0, rate_rad_s * p.mag_turn_window_s);
  const double turning_error_var = state_.mag_model_var_ut2 + state_.mag_hard_iron_covariance.trace() / 3.0;
  const double noise_var = state_.mag_noise_var_ut2;
  const double turn_var = noise_var + turning_error_var * turned_rad * turned_rad;
  const double departure_sq_per_axis = (field_inertial_ut - state_.mag_field_inertial_lp_ut).squaredNorm() / 3.0;
  const double turn_stat = departure_sq_per_axis / turn_var;
  state_.mag_turn_stat_lp += firstOrderLowpassGain(dt_s, kTurnStatLowpass_s) *
                             (std::min(turn_stat, 10.0 * p.mag_turn_nis_threshold) - state_.mag_turn_stat_lp);
  state_.mag_field_inertial_lp_ut +=
      firstOrderLowpassGain(dt_s, p.mag_turn_window_s) * (field_inertial_ut - state_.mag_field_inertial_lp_ut);
  const bool steady = state_.mag_turn_stat_lp <= p.mag_turn_nis_threshold;

  // Norm and dip of the corrected field, against the reference's.
  const double k_test = firstOrderLowpassGain(dt_s, p.mag_test_lowpass_s);
  state_.mag_norm_lp += k_test * (field_world_ut.norm() - state_.mag_norm_lp);
  state_.mag_dip_lp_rad += k_test * (dipOf(field_world_ut) - state_.mag_dip_lp_rad);

  MagTrust reason = MagTrust::kUsed;
  if (!steady) {
    reason = MagTrust::kTurning;
  } else if (std::abs(state_.mag_norm_lp - state_.mag_norm_ref) > p.mag_norm_threshold * state_.mag_norm_ref) {
    reason = MagTrust::kNormOff;
  } else if (std::abs(state_.mag_dip_lp_rad - state_.mag_dip_ref_rad) > p.mag_dip_threshold_rad) {
    reason = MagTrust::kDipOff;
  } else if (state_.mag_distrusted_s > 0.0) {
    // Return test: is this the field the gyro carried through the disturbance? Its heading
    // (what the field gives the filter) against the reference's, in the world as the gyro kept
    // it: I may have drifted by the bias's uncertainty times the time since, and the errors
    // that turn with the sensor count as far as it has turned since the reference.
    const double drift_rad = std::sqrt(state_.covariance.bottomRightCorner<3, 3>().trace() / 3.0) * state_.mag_distrusted_s;
    const double turned_since_rad =
        std::min(1.0, state_.mag_ref_q_inertial_from_sensor.angularDistance(state_.q_inertial_from_sensor));
    const Eigen::Quaterniond q_world_from_inertial = state_.x.q_world_from_sensor * state_.q_inertial_from_sensor.conjugate();
    const Eigen::Vector3d mean_world_ut = q_world_from_inertial * state_.mag_field_inertial_lp_ut;
    const Eigen::Vector3d reference_world_ut = q_world_from_inertial * state_.mag_field_inertial_ref_ut;
    const double heading_change_rad =
        so3::wrapAngle(so3::headingAboutUp(mean_world_ut) - so3::headingAboutUp(reference_world_ut));
    const double heading_var = (noise_var + turning_error_var * turned_since_rad * turned_since_rad) /
                                   std::max(reference_world_ut.head<2>().squaredNorm(), 1e-12) +
                               square(drift_rad);
    const double return_stat = square(heading_change_rad) / heading_var;
    if (return_stat > p.mag_turn_nis_threshold) reason = MagTrust::kTurning;
  }

  if (reason != MagTrust::kUsed) {
    state_.mag_consistent_s = 0.0;
    state_.mag_distrusted_s += dt_s;
    if (!steady) {
      state_.mag_candidate_s = 0.0;
    } else if (rate_rad_s >= p.mag_new_field_min_rate_rad_s) {
      state_.mag_candidate_s += dt_s;
    }
    if (state_.mag_candidate_s < p.mag_new_field_s) {
      fitCandidateHardIron(mag_sensor_ut, rate_rad_s, dt_s);
      ++state_.mag_disturbed;
      diagnostics_.mag_trust = reason;
      return;
    }
    adoptField(mag_sensor_ut);  // a new field, consistent with the gyro for long enough
  }
  state_.mag_candidate_s = 0.0;
  state_.mag_consistent_s += dt_s;
  if (state_.mag_consistent_s < p.mag_settle_s) {
    state_.mag_distrusted_s += dt_s;
    ++state_.mag_disturbed;
    diagnostics_.mag_trust = MagTrust::kSettling;
    return;
  }
  state_.mag_distrusted_s = 0.0;
  state_.mag_candidate_fit.reset();
  state_.mag_candidate_fit_s = 0.0;
  state_.mag_field_inertial_ref_ut +=
      firstOrderLowpassGain(dt_s, kReferenceLowpass_s) * (field_inertial_ut - state_.mag_field_inertial_ref_ut);
  state_.mag_ref_q_inertial_from_sensor = state_.q_inertial_from_sensor;
  learnTurnNoise(departure_sq_per_axis, turned_rad, dt_s);
  fitHardIron(mag_sensor_ut, rate_rad_s, dt_s);
  updateHeading(mag_sensor_ut);
}

namespace {
constexpr int kReadingsPerSolve = 8;  // the fits are solved a few times a tenth of a second
// The fits' errors (soft iron, the field's inhomogeneity) change as the sensor turns, over
// about a tenth of a second of motion: the readings within it are one error, not many.
constexpr double kFitCorrelation_s = 0.1;
double correlatedReadings(double dt_s) { return kFitCorrelation_s / dt_s; }
}

void RobustUkf::learnTurnNoise(double departure_sq_per_axis, double turned_rad, double dt_s) {
  // The turning test's variance, learned from the trusted field itself: the departure from the
  // mean, per axis squared, is a + b·θ² for a sensor that turned θ in the window — a the reading
  // noise, b the model's error per radian. A weighted recursive least-squares fit of [a, b]
  // (weights 1/prediction², as a χ² variable's spread grows with its mean) with forgetting;
  // the params, as a prior worth kPriorReadings readings, are the starting values.
  constexpr double kLearning_s = 30.0;
  const Eigen::Vector2d x(1.0, turned_rad * turned_rad);
  const double predicted = state_.mag_noise_var_ut2 + state_.mag_model_var_ut2 * x(1);
  const double weight = 1.0 / (predicted * predicted);
  const double forget = 1.0 - firstOrderLowpassGain(dt_s, kLearning_s);
  state_.mag_noise_information = forget * state_.mag_noise_information + weight * x * x.transpose();
  state_.mag_noise_moment = forget * state_.mag_noise_moment + weight * departure_sq_per_axis * x;
  const Eigen::Vector2d prior(square(params_.mag_noise_ut), square(params_.mag_model_error_ut));
  const Eigen::Vector2d prior_information(kPriorReadings / (prior(0) * prior(0)),
                                          kPriorReadings / ((prior(0) + prior(1)) * (prior(0) + prior(1))));
  Eigen::Matrix2d information = state_.mag_noise_information;
  information.diagonal() += prior_information;
  const Eigen::Vector2d learned =
      information.ldlt().solve(state_.mag_noise_moment + prior_information.cwiseProduct(prior));
  if (!learned.allFinite()) return;
  state_.mag_noise_var_ut2 = std::max(learned(0), square(kNoiseFloor_ut));
  state_.mag_model_var_ut2 = std::max(learned(1), square(kModelErrorFloor_ut));
}

double RobustUkf::fitReadingStd() const {
  // A reading's error as a point of the sphere: its noise as learned, but never below the
  // param, which also covers what makes the sphere an ellipsoid (residual soft iron).
  return std::max(params_.mag_noise_ut, std::sqrt(state_.mag_noise_var_ut2));
}

std::optional<RecursiveSphereFit::Estimate> RobustUkf::feedFit(RecursiveSphereFit& fit, const Eigen::Vector3d& mag_sensor_ut,
                                                              double memory_s, double prior_std_ut, double dt_s) {
  fit.add(mag_sensor_ut, fitReadingStd(), 1.0 - firstOrderLowpassGain(dt_s, memory_s));
  if (--state_.mag_fit_countdown > 0) return std::nullopt;
  state_.mag_fit_countdown = kReadingsPerSolve;
  std::optional<RecursiveSphereFit::Estimate> estimate =
      fit.solve({prior_std_ut, state_.mag_norm_initial_ut, 0.2}, correlatedReadings(dt_s));
  if (!estimate || estimate->residual_per_reading > params_.mag_fit_max_residual) return std::nullopt;
  return estimate;
}

void RobustUkf::fitHardIron(const Eigen::Vector3d& mag_sensor_ut, double rate_rad_s, double dt_s) {
  // Readings at rest repeat one direction: they add nothing to the centre but weight.
  if (rate_rad_s < params_.mag_new_field_min_rate_rad_s) return;
  const std::optional<RecursiveSphereFit::Estimate> fit = feedFit(
      state_.mag_fit, mag_sensor_ut, params_.mag_hard_iron_memory_s, params_.mag_initial_hard_iron_std_ut, dt_s);
  // Used once the sphere holds and the fit, widened for its correlated readings, is no less
  // certain than the prior in any direction; until then h stays at the prior's zero. (Waiting
  // for half the prior's std instead left a 5 µT hard iron unused through whole trials of
  // motion that turns the sensor about one axis, the heading wandering meanwhile.)
  if (!fit || fit->centre_covariance.diagonal().maxCoeff() > square(params_.mag_initial_hard_iron_std_ut)) return;
  state_.mag_hard_iron_ut = fit->centre;
  state_.mag_hard_iron_covariance = fit->centre_covariance;
  state_.mag_norm_ref = fit->radius;
  // kMagneticNorth keeps ψ_ref: the corrected field's north is the world's.
  if (params_.heading_reference == RobustUkfParams::HeadingReference::kInitialHeading) {
    state_.mag_heading_ref_rad = so3::headingAboutUp(state_.mag_anchor_q_world_from_sensor *
                                                     (state_.mag_anchor_sensor_ut - state_.mag_hard_iron_ut));
  }
}

void RobustUkf::fitCandidateHardIron(const Eigen::Vector3d& mag_sensor_ut, double rate_rad_s, double dt_s) {
  if (rate_rad_s < params_.mag_new_field_min_rate_rad_s) return;
  // Its memory is the time it must hold: readings from the change itself (a magnet being
  // put on or taken off) fade before it can be adopted. It is solved only once it has held.
  state_.mag_candidate_fit_s += dt_s;
  if (state_.mag_candidate_fit_s < params_.mag_new_field_s) {
    state_.mag_candidate_fit.add(mag_sensor_ut, fitReadingStd(), 1.0 - firstOrderLowpassGain(dt_s, params_.mag_new_field_s));
    return;
  }
  const std::optional<RecursiveSphereFit::Estimate> fit =
      feedFit(state_.mag_candidate_fit, mag_sensor_ut, params_.mag_new_field_s, params_.mag_candidate_std_ut, dt_s);
  // A new hard iron: the sphere holds, the centre is known to better than the first fit's
  // prior, and it differs from the one in use by more than both uncertainties.
  if (!fit || fit->centre_covariance.diagonal().maxCoeff() > 0.25 * square(params_.mag_initial_hard_iron_std_ut)) return;
  state_.mag_fit = state_.mag_candidate_fit;
  useHardIron(*fit, mag_sensor_ut);
}

void RobustUkf::useHardIron(const RecursiveSphereFit::Estimate& estimate, const Eigen::Vector3d& mag_sensor_ut) {
  state_.mag_hard_iron_ut = estimate.centre;
  state_.mag_hard_iron_covariance = estimate.centre_covariance;
  state_.mag_candidate_fit.reset();
  state_.mag_candidate_fit_s = 0.0;
  // The tests restart from the field as the new hard iron corrects it.
  const Eigen::Vector3d corrected_ut = mag_sensor_ut - estimate.centre;
  state_.mag_field_inertial_lp_ut = state_.q_inertial_from_sensor * corrected_ut;
  state_.mag_turn_stat_lp = 1.0;
  adoptField(mag_sensor_ut);
  state_.mag_norm_ref = estimate.radius;
}

void RobustUkf::updateHeading(const Eigen::Vector3d& mag_sensor_ut) {
  const Eigen::Vector3d field_world = state_.x.q_world_from_sensor * (mag_sensor_ut - state_.mag_hard_iron_ut);
  const double e = field_world.x();
  const double n = field_world.y();
  const double u = field_world.z();
  const double horizontal_sq = e * e + n * n;
  if (horizontal_sq < 1e-6 * field_world.squaredNorm()) return;
  // ψ = atan2(−e, n) is the heading of the field; the reference field's heading is ψ_ref.
  // Under a world-frame rotation δ: dψ = δz − (u/h²)(e δx + n δy). The tilt terms enter S
  // only ("consider").
  Mat<1, 6> H = Mat<1, 6>::Zero();
  H(0, 0) = -u * e / horizontal_sq;
  H(0, 1) = -u * n / horizontal_sq;
  H(0, 2) = 1.0;
  Vec<1> residual;
  residual(0) = so3::wrapAngle(state_.mag_heading_ref_rad - so3::headingAboutUp(field_world));
  // The field's own error across the horizontal field: the reading noise (as learned) and what
  // is still unknown of h, on top of the floor (what neither accounts for: soft iron, a field
  // that is not quite homogeneous).
  const double field_error_var = state_.mag_noise_var_ut2 + state_.mag_hard_iron_covariance.trace() / 3.0;
  Mat<1, 1> R;
  R(0, 0) = square(params_.mag_heading_noise_rad) + field_error_var / horizontal_sq;
  // The field may turn the estimate about the vertical and correct the gyro bias along the
  // vertical (the component that heading drift reveals), nothing else: a disturbance that
  // slips through can then never tilt the inclination, not even later through the bias.
  const Eigen::Vector3d up_sensor = state_.x.q_world_from_sensor.conjugate() * Eigen::Vector3d::UnitZ();
  Mat<6, 6> G = Mat<6, 6>::Zero();
  G(2, 2) = 1.0;
  G.bottomRightCorner<3, 3>() = up_sensor * up_sensor.transpose();
  bool accepted = false;
  diagnostics_.mag_nis = robust_ukf_detail::linearCorrection<1>(state_.x, state_.covariance, H, residual, R, G,
                                                                params_.mag_nis_gate, &accepted);
  diagnostics_.heading_innovation_rad = residual(0);
  diagnostics_.mag_used = accepted;
  diagnostics_.mag_trust = accepted ? MagTrust::kUsed : MagTrust::kGated;
  if (!accepted) ++state_.mag_disturbed;
}

}  // namespace armtracker
