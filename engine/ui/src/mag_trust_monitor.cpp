#include "armtracker/ui/mag_trust_monitor.hpp"

#include <array>

namespace armtracker::ui {

void MagTrustMonitor::reset() {
  recent_.clear();
  last_counter_ = 0;
  last_t_s_ = 0.0;
  shown_since_s_ = 0.0;
  last_used_t_s_.reset();
  readout_ = {};
}

void MagTrustMonitor::feed(std::span<const pipeline::FilterDiagnosticsSample> diagnostics) {
  // A new pipeline counts from 1 again: its newest sample is older than the last one seen.
  if (!diagnostics.empty() && diagnostics.back().sample_counter < last_counter_) reset();
  for (const pipeline::FilterDiagnosticsSample& d : diagnostics) {
    if (d.sample_counter <= last_counter_) continue;  // the ring gives its older samples again
    if (last_counter_ != 0 && d.t_s < last_t_s_) reset();  // a seek: a new run on the same pipeline
    add(d);
  }
}

void MagTrustMonitor::add(const pipeline::FilterDiagnosticsSample& d) {
  last_counter_ = d.sample_counter;
  last_t_s_ = d.t_s;
  ++readout_.samples;
  if (magDistrusted(d.mag_trust)) ++readout_.distrusted_samples;
  if (d.mag_trust == MagTrust::kUsed) last_used_t_s_ = d.t_s;
  readout_.since_used_s = last_used_t_s_ ? std::optional<double>(d.t_s - *last_used_t_s_) : std::nullopt;

  recent_.push_back({d.t_s, d.mag_trust});
  while (recent_.size() > 1 && d.t_s - recent_.front().t_s > kWindow_s) recent_.pop_front();
  std::array<int, 8> counts{};
  for (const Recent& r : recent_) ++counts[static_cast<std::size_t>(r.trust) % counts.size()];
  MagTrust dominant = d.mag_trust;  // the newest wins a tie
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] > counts[static_cast<std::size_t>(dominant)]) dominant = static_cast<MagTrust>(k);
  }
  const bool first = readout_.samples == 1;
  if (first || (dominant != readout_.shown && d.t_s - shown_since_s_ >= kHold_s)) {
    readout_.shown = dominant;
    shown_since_s_ = d.t_s;
  }
  readout_.shown_for_s = d.t_s - shown_since_s_;
}

}  // namespace armtracker::ui
