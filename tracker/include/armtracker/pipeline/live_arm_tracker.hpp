#pragma once
// The pipeline's side of the one tracking path (tracking/arm_tracker.hpp): a source's samples
// into ArmTracker, its output into the ArmState the pipeline publishes, and live tuning.
// `armtracker track` on a recording runs the same ArmTracker (trackRecording), so with
// ArmTrackingParams::hindsight off the two give the same states sample by sample.
#include <cstdint>
#include <memory>

#include "armtracker/filter/orientation_filter.hpp"
#include "armtracker/pipeline/arm_state.hpp"
#include "armtracker/pipeline/sample_source.hpp"
#include "armtracker/pipeline/tuning.hpp"
#include "armtracker/tracking/arm_tracker.hpp"

namespace armtracker::pipeline {

class LiveArmTracker {
 public:
  // Validates params (throws std::invalid_argument).
  explicit LiveArmTracker(const ArmTrackingParams& params) : tracker_(params) {}
  // One sample → the state (sample_counter and time stamps are left to the caller): kTracking
  // once G is fixed, kInitialising with the T-pose as the pose and what the last window lacked
  // before (ArmState::tpose_status).
  ArmState update(const RawSample& sample);
  void reset() { tracker_.reset(); }  // a new run: new filter state, new T-pose window
  const RejectionCounts& rejections() const { return tracker_.filter().rejections(); }
  std::uint64_t divergenceResets() const { return tracker_.filter().divergenceResets(); }

  // Live tuning (pipeline/tuning.hpp; defined in live_arm_tracker_tuning.cpp). Rebuilds the
  // filter with `config` (validated; throws std::invalid_argument naming the field) and carries
  // the old filter's state over, so the estimate continues without a jump: all three filters
  // (robust, paper, madgwick) expose their State, and the robust filter's accelerometer
  // low-pass is re-timed from its current output when its time constant changed.
  void setFilterConfig(const FilterConfig& config);
  // The filter's per-sample facts of the last update (NIS, heading innovation) into `out`.
  void fillFilterDiagnostics(FilterDiagnosticsSample& out) const;

 private:
  ArmTracker tracker_;
};

}  // namespace armtracker::pipeline
