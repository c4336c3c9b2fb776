// The magnetometer's readout (ui/mag_trust_monitor.hpp) and the heading badge (view_status.hpp):
// a verdict that flickers sample by sample is shown calm, held and by its most frequent value.
#include <doctest/doctest.h>

#include <vector>

#include "armtracker/ui/mag_trust_monitor.hpp"
#include "armtracker/ui/panels.hpp"
#include "armtracker/ui/view_status.hpp"

using namespace armtracker;
using namespace armtracker::ui;

namespace {

pipeline::FilterDiagnosticsSample sample(std::uint64_t counter, MagTrust trust) {
  pipeline::FilterDiagnosticsSample d;
  d.sample_counter = counter;
  d.t_s = 0.01 * static_cast<double>(counter);  // 100 Hz
  d.mag_trust = trust;
  return d;
}

}  // namespace

TEST_CASE("mag trust: a flickering verdict is shown by its most frequent value, held at least 0.3 s, counted over the run") {
  MagTrustMonitor monitor;
  std::vector<pipeline::FilterDiagnosticsSample> ring;
  std::uint64_t n = 0;
  const auto feed = [&](MagTrust trust, int samples) {
    for (int k = 0; k < samples; ++k) ring.push_back(sample(++n, trust));
    monitor.feed(ring);  // the whole ring again, as every frame: seen samples are skipped
  };
  feed(MagTrust::kUsed, 100);
  CHECK(monitor.readout().shown == MagTrust::kUsed);
  CHECK(monitor.readout().since_used_s == doctest::Approx(0.0));
  // One disturbed sample in four: still "in use" (the window's most frequent).
  for (int k = 0; k < 20; ++k) {
    feed(MagTrust::kNormOff, 1);
    feed(MagTrust::kUsed, 3);
    CHECK(monitor.readout().shown == MagTrust::kUsed);
  }
  CHECK(monitor.readout().distrusted_samples == 20);
  // A real disturbance: it takes over once it is the window's majority, then stays while it
  // lasts, and its time since the field was used grows.
  feed(MagTrust::kNormOff, 30);
  CHECK(monitor.readout().shown == MagTrust::kNormOff);
  feed(MagTrust::kNormOff, 70);
  CHECK(monitor.readout().shown_for_s >= 0.6);
  CHECK(monitor.readout().since_used_s == doctest::Approx(1.0));
  CHECK(headingBadge(monitor.readout())->gyro_only);
  CHECK(magnetometerLine(monitor.readout()).find("magnetometer: field strength off for ") == 0);
  // A brief return of "in use" (0.1 s) does not replace it: held.
  feed(MagTrust::kUsed, 10);
  CHECK(monitor.readout().shown == MagTrust::kNormOff);
  feed(MagTrust::kUsed, 50);
  CHECK(monitor.readout().shown == MagTrust::kUsed);
  CHECK(headingBadge(monitor.readout())->title == "heading: magnetometer");
  CHECK(monitor.readout().distrusted_samples == 120);
  // A new pipeline counts from 1 again: a new run.
  ring = {sample(1, MagTrust::kGated)};
  monitor.feed(ring);
  CHECK(monitor.readout().samples == 1);
  CHECK(monitor.readout().shown == MagTrust::kGated);
  CHECK_FALSE(monitor.readout().since_used_s);
  CHECK(headingBadge(monitor.readout())->detail == "heading jump rejected, field not used yet");
}

TEST_CASE("mag trust: no badge before a sample or for a filter that does not report it") {
  MagTrustMonitor monitor;
  CHECK_FALSE(headingBadge(monitor.readout()));
  const std::vector<pipeline::FilterDiagnosticsSample> ring = {sample(1, MagTrust::kNotReported)};
  monitor.feed(ring);
  CHECK_FALSE(headingBadge(monitor.readout()));
  CHECK(magnetometerLine(monitor.readout()) == "magnetometer: not reported");
}
