// How sure the tracker is (docs/tracking.md, "How sure the tracker is"): the attitude
// covariance in G with G's own (tracking/attitude_uncertainty.hpp), the heading and tilt std
// from it, and the NEES and ±2σ statistics that check it against the truth (eval/consistency.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "armtracker/conventions.hpp"
#include "armtracker/eval/consistency.hpp"
#include "armtracker/math/so3.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/tracking/arm_tracker.hpp"
#include "armtracker/tracking/arm_tracking.hpp"

using namespace armtracker;

namespace {

Eigen::Quaterniond randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double angle_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, axis.normalized()));
}

// An anisotropic covariance turned off the axes, so that a wrong axis or frame shows.
AttitudeUncertainty tiltedUncertainty() {
  AttitudeUncertainty u;
  const Eigen::Matrix3d r = about({1.0, 2.0, 0.5}, 0.7).toRotationMatrix();
  const Eigen::Vector3d std_rad(0.01, 0.03, 0.08);
  u.covariance_G_rad2 = r * std_rad.cwiseAbs2().asDiagonal() * r.transpose();
  u.up_G = Eigen::Vector3d(0.2, -0.1, 1.0).normalized();  // G a little off level
  return u;
}

struct Draws {
  eval::AttitudeConsistency told, overconfident;
};

// N errors drawn from N(0, u.covariance_G_rad2), each made into a truth beside a random
// estimate, measured against u and against u with its covariance a quarter of the real one.
Draws drawAgainst(const AttitudeUncertainty& u, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Matrix3d l = u.covariance_G_rad2.llt().matrixL();
  AttitudeUncertainty overconfident = u;
  overconfident.covariance_G_rad2 *= 0.25;
  eval::ConsistencyAccumulator told, too_sure;
  for (int k = 0; k < n; ++k) {
    const Eigen::Quaterniond q_est = randomRotation(rng);
    const Eigen::Vector3d delta = l * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    const Eigen::Quaterniond q_truth = so3::exp(delta) * q_est;  // the covariance's convention
    const Eigen::Vector3d e = eval::attitudeErrorLeft_rad(q_est, q_truth);
    told.add(e, u);
    too_sure.add(e, overconfident);
  }
  return {told.result(), too_sure.result()};
}

}  // namespace

TEST_CASE("consistency: the attitude error is the left perturbation in G, not the arm's own frame") {
  // The arm raised forward and turned: its own z is far from G's. The truth is the estimate
  // turned 0.02 rad about G's vertical, so the error is a pure heading error in G.
  const Eigen::Quaterniond q_est = about(Eigen::Vector3d::UnitZ(), 0.5) * about(Eigen::Vector3d::UnitY(), -1.2);
  const Eigen::Quaterniond q_truth = about(Eigen::Vector3d::UnitZ(), 0.02) * q_est;
  const Eigen::Vector3d e = eval::attitudeErrorLeft_rad(q_est, q_truth);
  CHECK((e - Eigen::Vector3d(0.0, 0.0, 0.02)).norm() < 1e-12);  // rounding only
  // q_truth⁻¹ ⊗ q_est, the error in the arm's frame, has its axis elsewhere: a test that could
  // not tell them apart would pass either.
  const Eigen::Vector3d body = so3::log(q_truth.conjugate() * q_est);
  CHECK(std::abs(body.normalized().z()) < 0.5);
  // NEES and the heading use that vector: only the vertical variance matters here.
  AttitudeUncertainty u;
  u.covariance_G_rad2 = Eigen::Vector3d(1e-6, 1e-6, 4e-4).asDiagonal();
  eval::ConsistencyAccumulator accumulator;
  accumulator.add(e, u);
  const eval::AttitudeConsistency c = accumulator.result();
  CHECK(c.nees_mean == doctest::Approx(0.02 * 0.02 / 4e-4).epsilon(1e-9));  // = 1
  CHECK(c.heading_within_2sigma == 1.0);  // 0.02 rad = 1σ
  // Round trip with the covariance's retraction, for random attitudes and errors.
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 0.3);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Quaterniond q = randomRotation(rng);
    const Eigen::Vector3d delta(normal(rng), normal(rng), normal(rng));
    CHECK((eval::attitudeErrorLeft_rad(q, so3::retractLeft(q, delta)) - delta).norm() < 1e-9);  // rounding only
  }
}

TEST_CASE("consistency: errors drawn from the covariance give NEES 3 and 95.4 % within 2 sigma, seed 5") {
  constexpr int kSamples = 20000;
  const Draws d = drawAgainst(tiltedUncertainty(), kSamples, 5);
  MESSAGE("NEES " << d.told.nees_mean << ", within 2 sigma " << d.told.heading_within_2sigma << "; a quarter of P: NEES "
                  << d.overconfident.nees_mean << ", within " << d.overconfident.heading_within_2sigma);
  CHECK(d.told.samples == kSamples);
  // χ²₃ has variance 6: the mean of 20000 has std 0.017; 0.1 is 6 of them.
  CHECK(d.told.nees_mean == doctest::Approx(3.0).epsilon(0.1 / 3.0));
  // A binomial fraction of 20000 at 0.954 has std 0.0015; 0.008 is 5 of them.
  CHECK(std::abs(d.told.heading_within_2sigma - 0.9545) < 0.008);
  // A covariance four times too small: NEES ×4, and ±2σ of half the std is the real ±1σ.
  CHECK(d.overconfident.nees_mean == doctest::Approx(12.0).epsilon(0.4 / 12.0));
  CHECK(std::abs(d.overconfident.heading_within_2sigma - 0.6827) < 0.015);
}

TEST_CASE("consistency: no sample counted gives NaN and 0 samples, and the trial mean skips it") {
  const eval::AttitudeConsistency none = eval::ConsistencyAccumulator{}.result();
  CHECK(none.samples == 0);
  CHECK(std::isnan(none.nees_mean));
  eval::ConsistencyMean mean;
  mean.add(none);
  mean.add({2.0, 0.9, 10});
  mean.add({4.0, 0.7, 30});
  CHECK(mean.mean().nees_mean == doctest::Approx(3.0));
  CHECK(mean.mean().heading_within_2sigma == doctest::Approx(0.8));
  CHECK(mean.mean().samples == 40);
}

TEST_CASE("attitude uncertainty: turned into G, G's own added, the heading about the vertical wherever G puts it") {
  // G's z lies horizontal in ENU here: the heading is about ENU's up whatever G calls it.
  const Eigen::Quaterniond q_G_from_enu = about(Eigen::Vector3d::UnitX(), kPi / 2.0) * about(Eigen::Vector3d::UnitZ(), 0.4);
  const Eigen::Matrix3d now_enu = Eigen::Vector3d(1e-4, 4e-4, 9e-4).asDiagonal();
  const Eigen::Matrix3d reference_enu = Eigen::Vector3d(0.0, 0.0, 16e-4).asDiagonal();
  const AttitudeUncertainty u = attitudeUncertaintyInG(q_G_from_enu, now_enu, reference_enu);
  const Eigen::Matrix3d r = q_G_from_enu.toRotationMatrix();
  CHECK((u.covariance_G_rad2 - r * (now_enu + reference_enu) * r.transpose()).norm() < 1e-15);  // rounding only
  CHECK((u.up_G - Eigen::Vector3d(0.0, -1.0, 0.0)).norm() < 1e-12);
  CHECK(headingStd_rad(u) == doctest::Approx(std::sqrt(9e-4 + 16e-4)).epsilon(1e-9));
  CHECK(tiltStd_rad(u) == doctest::Approx(std::sqrt(0.5 * (1e-4 + 4e-4))).epsilon(1e-9));
  // ENU itself as G (--init accmag): the filter's alone.
  const AttitudeUncertainty enu = attitudeUncertaintyInG(Eigen::Quaterniond::Identity(), now_enu, Eigen::Matrix3d::Zero());
  CHECK(headingStd_rad(enu) == doctest::Approx(0.03).epsilon(1e-9));
}

TEST_CASE("attitude uncertainty: the tracker gives it from G's fixing on, with the T-pose's own, for the UKFs only") {
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kReachForward;
  spec.speed = sim::Speed::kMedium;
  spec.duration_s = 8.0;
  spec.seed = 3;
  const ArmGeometry geometry;
  const ArmRecording recording = sim::toRecording(
      sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{}, geometry, spec.duration_s, spec.seed));
  for (const std::string& name : filterNames()) {
    INFO(name);
    ArmTrackingParams params;
    params.filter_name = name;
    ArmTracker tracker(params);
    bool fixed = false, any = false;
    for (std::size_t i = 0; i < recording.samples.size(); ++i) {
      const ArmTrackerOutput out = tracker.update({recording.samples[i], recording.pot_raw.at(i), std::nullopt, false});
      CHECK(!(out.attitude_uncertainty && !out.reference_set));  // none before G is fixed
      if (!out.attitude_uncertainty) continue;
      any = true;
      if (!fixed) {
        // At the T-pose sample the filter's error now and the reference's are one covariance,
        // counted twice (independent, as the header says): the heading variance doubles.
        fixed = true;
        const Eigen::Matrix3d p_enu = *tracker.filter().attitudeCovariance();
        const double heading_enu_rad2 = p_enu(2, 2);
        CHECK(headingStd_rad(*out.attitude_uncertainty) == doctest::Approx(std::sqrt(2.0 * heading_enu_rad2)).epsilon(1e-6));
        CHECK(out.attitude_uncertainty->up_G.z() > 0.99);  // G is levelled by the T-pose
      }
    }
    CHECK(any == filterKeepsCovariance(name));
  }
}

TEST_CASE("attitude uncertainty: trackRecording keeps it per sample from reference_index, hindsight or not") {
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kShoulderFlexion;
  spec.speed = sim::Speed::kRapid;
  spec.duration_s = 10.0;
  spec.seed = 2;
  const ArmGeometry geometry;
  const ArmRecording recording = sim::toRecording(
      sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{}, geometry, spec.duration_s, spec.seed));
  ArmTrackingParams params;
  const ArmTrack hindsight = trackRecording(recording, params);
  params.hindsight = false;
  const ArmTrack live = trackRecording(recording, params);
  REQUIRE(hindsight.attitude_uncertainty.size() == hindsight.t_s.size());
  for (std::size_t i = 0; i < hindsight.t_s.size(); ++i) {
    CHECK(hindsight.attitude_uncertainty[i].has_value() == (i >= hindsight.reference_index));
    if (!hindsight.attitude_uncertainty[i]) continue;
    // Hindsight turns G about its vertical only (the lever-arm fit): the heading std stays.
    CHECK(headingStd_rad(*hindsight.attitude_uncertainty[i]) ==
          doctest::Approx(headingStd_rad(*live.attitude_uncertainty[i])).epsilon(1e-6));
  }
  const eval::AttitudeConsistency c = eval::attitudeConsistency(hindsight, recording);
  CHECK(c.samples == hindsight.t_s.size() - hindsight.reference_index);
  CHECK(c.nees_mean > 0.0);
}
