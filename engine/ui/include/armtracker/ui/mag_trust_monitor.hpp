#pragma once
// What the viewer says about the magnetometer (docs/viewer.md, "The heading"): the filter's
// per-sample MagTrust (filter/mag_trust.hpp), calmed for a person to read. The filter may change
// its verdict from one sample to the next; shown as it comes, the heading badge would flicker.
// So the readout shows the verdict that was most frequent over the last kWindow_s of sample time
// (the newest sample's wins a tie), and keeps a shown verdict at least kHold_s of sample time
// before the next one replaces it. It also counts, over the run, how many samples the field was
// distrusted on, and how long ago (sample time) it was last used.
//
// Fed on the UI thread with the diagnostics ring's snapshot every frame (ViewerSession::views);
// samples already seen (by sample_counter) are skipped, and a sample that goes back (a new
// pipeline, a replay's seek: its counter or time is below the last one) starts a new run.
#include <cstdint>
#include <deque>
#include <optional>
#include <span>

#include "armtracker/filter/mag_trust.hpp"
#include "armtracker/pipeline/tuning.hpp"

namespace armtracker::ui {

struct MagTrustReadout {
  // The verdict to show (kNotReported before any sample, or from a filter that does not say).
  MagTrust shown = MagTrust::kNotReported;
  double shown_for_s = 0.0;  // since `shown` took over, s of sample time
  // Since the last sample on which the field corrected the heading (kUsed), s of sample time;
  // unset when it has not been used in this run.
  std::optional<double> since_used_s;
  std::uint64_t samples = 0;             // fed in this run
  std::uint64_t distrusted_samples = 0;  // ... with magDistrusted(trust)
};

// The heading is the gyro's alone: the field is distrusted, or there is no reading to use.
constexpr bool headingFromGyroOnly(MagTrust trust) { return magDistrusted(trust) || trust == MagTrust::kNoReading; }

class MagTrustMonitor {
 public:
  static constexpr double kWindow_s = 0.5;  // the window whose most frequent verdict is shown
  static constexpr double kHold_s = 0.3;    // the least time a shown verdict stays
  // The diagnostics, oldest first (Pipeline::diagnostics).
  void feed(std::span<const pipeline::FilterDiagnosticsSample> diagnostics);
  void reset();
  const MagTrustReadout& readout() const { return readout_; }

 private:
  void add(const pipeline::FilterDiagnosticsSample& d);
  struct Recent {
    double t_s;
    MagTrust trust;
  };
  std::deque<Recent> recent_;  // the last kWindow_s of samples
  std::uint64_t last_counter_ = 0;
  double last_t_s_ = 0.0;
  double shown_since_s_ = 0.0;
  std::optional<double> last_used_t_s_;
  MagTrustReadout readout_;
};

}  // namespace armtracker::ui
