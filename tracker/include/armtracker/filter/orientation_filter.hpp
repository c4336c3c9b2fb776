#pragma once
// The interface the command line, the benchmarks and (later) the live pipeline use to run any
// of the orientation filters on a stream of samples. Each filter also has its own concrete
// class with Params / State / Diagnostics (docs/conventions.md, "Filters: Params, State,
// Diagnostics"); this is the thin common face.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "armtracker/sensors/imu_sample.hpp"

namespace armtracker {

// How the world frame is chosen at the first usable sample.
enum class InitMode {
  kAccMag,  // absolute east-north-up from the first accelerometer + magnetometer reading
  kTPose,   // the paper's T-pose (Fig. 1): world G = the IMU frame at the start, q0 = identity
};

class OrientationFilter {
 public:
  virtual ~OrientationFilter() = default;
  // Consumes one sample in time order. Unusable parts are rejected and counted, never used.
  virtual void update(const ImuSample& sample) = 0;
  // q_world_from_sensor; identity until initialized().
  virtual Eigen::Quaterniond orientation() const = 0;
  virtual bool initialized() const = 0;
  virtual const RejectionCounts& rejections() const = 0;
  // Back to the state of a newly constructed filter with the same params.
  virtual void reset() = 0;
  // Times the filter found itself diverged and re-initialised (RobustUkf's monitor); a
  // filter without a monitor never does.
  virtual std::uint64_t divergenceResets() const { return 0; }
  // The covariance of the attitude error, rad², as a left perturbation in the frame that
  // orientation() maps into: q_true = exp(δθ) ⊗ orientation(), δθ ~ N(0, P). Empty for a filter
  // that keeps none (Madgwick's) and until initialized().
  virtual std::optional<Eigen::Matrix3d> attitudeCovariance() const { return std::nullopt; }
};

}  // namespace armtracker
