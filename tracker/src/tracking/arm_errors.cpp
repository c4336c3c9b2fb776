#include "armtracker/tracking/arm_errors.hpp"

#include <cmath>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "armtracker/math/so3.hpp"

namespace armtracker {

ArmErrors armErrors(const ArmTrack& track, const ArmRecording& recording) {
  if (recording.truth.size() != track.t_s.size()) {
    throw std::invalid_argument("armErrors: the recording has no truth for every sample");
  }
  ArmErrors e;
  double elbow_sq = 0.0, wrist_sq = 0.0, orientation_sq = 0.0, angle_sq = 0.0;
  for (std::size_t i = 0; i < track.t_s.size(); ++i) {
    const ArmTruth& truth = recording.truth[i];
    if (!truth.q_G_from_upperarm.coeffs().allFinite()) continue;
    elbow_sq += (track.elbow_G_m[i] - truth.elbow_G_m).squaredNorm();
    wrist_sq += (track.wrist_G_m[i] - truth.wrist_G_m).squaredNorm();
    const double orientation_deg = so3::angleBetween(track.q_G_from_upperarm[i], truth.q_G_from_upperarm) * kDegPerRad;
    orientation_sq += orientation_deg * orientation_deg;
    const double angle_deg = (track.elbow_rad[i] - truth.elbow_rad) * kDegPerRad;
    angle_sq += angle_deg * angle_deg;
    ++e.samples;
  }
  if (e.samples > 0) {
    const double n = static_cast<double>(e.samples);
    e.elbow_rmse_m = std::sqrt(elbow_sq / n);
    e.wrist_rmse_m = std::sqrt(wrist_sq / n);
    e.orientation_rmse_deg = std::sqrt(orientation_sq / n);
    e.elbow_angle_rmse_deg = std::sqrt(angle_sq / n);
  }
  return e;
}

}  // namespace armtracker
