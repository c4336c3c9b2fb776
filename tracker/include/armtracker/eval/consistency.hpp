#pragma once
// Whether the tracker's covariance is honest against the truth (the simulator's): the attitude
// NEES and how often the heading error lies within ±2σ.
//
// The error of the upper arm's attitude in G is a left perturbation in G, as its covariance is
// (tracking/attitude_uncertainty.hpp): q_truth = exp(e) ⊗ q_est, e = log(q_truth ⊗ q_est⁻¹).
// (q_truth⁻¹ ⊗ q_est would be the error in the arm's own frame, whose covariance is another.)
//   NEES     eᵀ P⁻¹ e, χ² with 3 dof for an honest P: mean 3;
//   heading  e · up_G, the error about G's vertical, against σ = headingStd_rad: within ±2σ for
//            95.4 % of the samples of an honest P.
// Only the samples with an uncertainty count (those after G was fixed, of a filter that keeps
// a covariance) and a finite truth.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <limits>

#include "armtracker/tracking/arm_recording.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/attitude_uncertainty.hpp"

namespace armtracker::eval {

// e with q_truth = exp(e) ⊗ q_est, rad (|e| ≤ π).
Eigen::Vector3d attitudeErrorLeft_rad(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_truth);

struct AttitudeConsistency {
  double nees_mean = std::numeric_limits<double>::quiet_NaN();  // 3 for an honest covariance
  // Fraction of the samples whose heading error is within ±2σ, [0, 1]; 0.954 for an honest one.
  double heading_within_2sigma = std::numeric_limits<double>::quiet_NaN();
  std::size_t samples = 0;  // 0 (and NaN above) when none counted
};

class ConsistencyAccumulator {
 public:
  void add(const Eigen::Vector3d& error_G_rad, const AttitudeUncertainty& uncertainty);
  AttitudeConsistency result() const;

 private:
  double nees_sum_ = 0.0;
  std::size_t within_ = 0;
  std::size_t samples_ = 0;
};

// Over the samples of `track` with an uncertainty and truth. Throws std::invalid_argument when
// the recording has no truth for every sample.
AttitudeConsistency attitudeConsistency(const ArmTrack& track, const ArmRecording& recording);

// The means over trials of their NEES means and fractions (trials with no sample are left out).
class ConsistencyMean {
 public:
  void add(const AttitudeConsistency& trial);
  AttitudeConsistency mean() const;

 private:
  double nees_sum_ = 0.0;
  double within_sum_ = 0.0;
  std::size_t trials_ = 0;
  std::size_t samples_ = 0;
};

}  // namespace armtracker::eval
