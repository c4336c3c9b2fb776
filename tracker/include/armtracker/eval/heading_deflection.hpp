#pragma once
// How far a magnetic disturbance turns an orientation estimate's heading, and how much of that
// is left after the disturbance is gone (the simulator's disturbed suite, sim/bench_suites.hpp).
//
// The heading error at each sample is the twist about z of G of the error rotation in G,
// e = q_est ⊗ q_reference⁻¹ (the reference is the truth, or the same tracker's output on the
// trial without its disturbance: eval/disturbed_trial.hpp): 2·atan2(e_z, e_w), wrapped to (−180°, 180°] (signed, unlike the BROAD
// heading error of orientation_metrics.hpp). Its baseline is the circular mean over the samples
// in [onset − 1 s, onset): the error the estimate already had, which the disturbance did not
// cause. The deflection is the heading error minus the baseline, wrapped; the results are its
// magnitude, in degrees:
//   peak      the largest |deflection| over [onset, end] (the samples up to the last one when
//             the series ends first, or the disturbance stays);
//   left_*    |deflection| at the first sample at or after end + 1 s, + 2 s, + 5 s (unset when
//             the disturbance stays or the series ends before);
//   final     |deflection| at the last sample (for a disturbance that stays: what the estimate
//             kept of it at the end of the run).
// end is when the added field is gone (sim::MagDisturbance::end_s(), ∞ when it stays).
#include <Eigen/Geometry>
#include <optional>
#include <span>

namespace armtracker::eval {

struct HeadingDeflection {
  double baseline_deg = 0.0;  // mean heading error before the onset, (−180, 180]
  double peak_deg = 0.0;      // [0, 180]
  std::optional<double> left_1s_deg;
  std::optional<double> left_2s_deg;
  std::optional<double> left_5s_deg;
  double final_deg = 0.0;
};

// Signed heading error of q_est against q_true about z of their common world frame, rad,
// (−π, π] (header comment).
double headingError_rad(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_true);

// t_s increasing; the three spans of one size; q_reference is the truth or another estimate. Throws std::invalid_argument when the sizes
// differ, onset_s or end_s is not a number, end_s < onset_s, no sample lies in
// [onset_s − 1, onset_s) or none at or after onset_s.
HeadingDeflection headingDeflection(std::span<const double> t_s, std::span<const Eigen::Quaterniond> q_est,
                                    std::span<const Eigen::Quaterniond> q_reference, double onset_s, double end_s);

}  // namespace armtracker::eval
