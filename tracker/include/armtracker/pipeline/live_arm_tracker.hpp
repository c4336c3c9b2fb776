#pragma once
// Whole-arm tracking one sample at a time: the live form of trackRecording()
// (tracking/arm_tracking.hpp), with the same filter, T-pose reference, tilt alignment and
// kinematics, and the same yaw resets (OutputFrame), so a live run and `armtracker track` on the
// same samples give the same states once the T-pose window is over (tested to 1e-12).
//
// The batch code fixes the reference at the end of the T-pose window and applies it to the
// window's own samples afterwards; live, those samples are reported as kInitialising with the
// T-pose itself as the pose (the arm is held still in it), and every later sample is final.
// Both take the first window that is a still T-pose (TPoseWindowSearch): a run that starts
// moving, or with the arm hanging, keeps waiting, each state saying why (ArmState::tpose_status).
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>

#include "armtracker/filter/orientation_filter.hpp"
#include "armtracker/pipeline/arm_state.hpp"
#include "armtracker/pipeline/sample_source.hpp"
#include "armtracker/pipeline/tuning.hpp"
#include "armtracker/tracking/arm_tracking.hpp"

namespace armtracker::pipeline {

class LiveArmTracker {
 public:
  // Validates params (throws std::invalid_argument).
  explicit LiveArmTracker(const ArmTrackingParams& params);
  // One sample → the state (sample_counter and time stamps are left to the caller). A
  // sample with neither pot_counts nor elbow_rad keeps the previous elbow angle. A sample with
  // yaw_reset re-aligns G's heading from itself on (OutputFrame::resetHeading), as
  // trackRecording does for a recording's reset at that sample; before G is fixed (while
  // kInitialising) it does nothing: the T-pose about to be measured defines the heading anyway.
  ArmState update(const RawSample& sample);
  void reset();  // a new run: new filter state, new T-pose window
  const RejectionCounts& rejections() const { return filter_->rejections(); }
  std::uint64_t divergenceResets() const { return filter_->divergenceResets(); }

  // Live tuning (pipeline/tuning.hpp; defined in live_arm_tracker_tuning.cpp). Rebuilds the
  // filter with `config` (validated; throws std::invalid_argument naming the field) and carries
  // the old filter's state over, so the estimate continues without a jump: all three filters
  // (robust, paper, madgwick) expose their State, and the robust filter's accelerometer
  // low-pass is re-timed from its current output when its time constant changed.
  void setFilterConfig(const FilterConfig& config);
  // The filter's per-sample facts of the last update (NIS, heading innovation) into `out`.
  void fillFilterDiagnostics(FilterDiagnosticsSample& out) const;

 private:
  ArmTrackingParams params_;
  std::unique_ptr<OrientationFilter> filter_;
  bool reference_set_ = false;
  // With kTPose and a window (tpose_alignment_s > 0); empty otherwise.
  std::optional<TPoseWindowSearch> search_;
  OutputFrame frame_;  // G, as trackRecording maps into it
  std::uint64_t yaw_resets_ = 0;
  double last_yaw_reset_t_s_ = std::numeric_limits<double>::quiet_NaN();
  double elbow_rad_ = 0.0;
};

}  // namespace armtracker::pipeline
