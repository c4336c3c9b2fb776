// LiveArmTracker's live-tuning half (live_arm_tracker.hpp): kept apart from the per-sample
// tracking so the two can change independently.
#include "armtracker/filter/madgwick.hpp"
#include "armtracker/filter/paper_ukf.hpp"
#include "armtracker/filter/robust_ukf.hpp"
#include "armtracker/pipeline/live_arm_tracker.hpp"

namespace armtracker::pipeline {

namespace {

// A new filter of the same type with the new params and the old one's state. The state was
// produced under the old params, which is what a filter whose params change at this instant
// has: covariance and bias carry over, the new noises act from the next sample on.
std::unique_ptr<OrientationFilter> rebuildKeepingState(const OrientationFilter& old, const FilterConfig& config) {
  if (const auto* robust = dynamic_cast<const RobustUkf*>(&old)) {
    auto next = std::make_unique<RobustUkf>(config.robust);
    RobustUkfState state = robust->state();
    // The accelerometer low-pass keeps its coefficients in the state; re-time it from its
    // current output so a new time constant takes effect now, without a step.
    auto& lowpass = state.accel_inertial_lp;
    if (config.robust.accel_lowpass_s > 0.0 && lowpass.samplePeriod_s() > 0.0 &&
        config.robust.accel_lowpass_s != robust->params().accel_lowpass_s) {
      const Eigen::Vector3d current = lowpass.output();
      lowpass.setTimeConstant(config.robust.accel_lowpass_s, lowpass.samplePeriod_s());
      lowpass.resetTo(current);
    }
    next->setState(state);
    return next;
  }
  if (const auto* paper = dynamic_cast<const PaperUkf*>(&old)) {
    auto next = std::make_unique<PaperUkf>(config.paper);
    next->setState(paper->state());
    return next;
  }
  if (const auto* madgwick = dynamic_cast<const MadgwickFilter*>(&old)) {
    auto next = std::make_unique<MadgwickFilter>(config.madgwick);
    next->setState(madgwick->state());
    return next;
  }
  throw std::invalid_argument("LiveArmTracker::setFilterConfig: this filter type cannot be re-tuned live");
}

}  // namespace

void LiveArmTracker::setFilterConfig(const FilterConfig& config) {
  FilterConfig tracking_config = config;
  tracking_config.setForTracking();  // as ArmTracker makes it: G comes from the T-pose
  tracking_config.robust.validate();
  tracking_config.paper.validate();
  tracking_config.madgwick.validate();
  tracker_.replaceFilter(rebuildKeepingState(tracker_.filter(), tracking_config));
}

void LiveArmTracker::fillFilterDiagnostics(FilterDiagnosticsSample& out) const {
  if (const auto* robust = dynamic_cast<const RobustUkf*>(&tracker_.filter())) {
    const RobustUkfDiagnostics& d = robust->diagnostics();
    const ReportedNis nis = reportedNis(d);
    out.accel_nis = nis.accel_nis;
    out.mag_nis = nis.mag_nis;
    if (d.mag_used || d.mag_nis > 0.0) out.heading_innovation_rad = d.heading_innovation_rad;
    out.mag_trust = d.mag_trust;
    out.at_rest = d.at_rest;
  } else if (const auto* paper = dynamic_cast<const PaperUkf*>(&tracker_.filter())) {
    const PaperUkfDiagnostics& d = paper->diagnostics();
    out.paper_rows = d.measured_rows;
    if (d.measured_rows > 0) out.accel_nis = d.nis;
  }
}

}  // namespace armtracker::pipeline
