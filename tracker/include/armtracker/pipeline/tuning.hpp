#pragma once
// Live tuning of the running pipeline (the UI's noise panel): new filter params submitted from
// any thread and applied by the worker between two samples, and per-sample filter diagnostics
// (NIS, innovations, raw sensors) published to readers without blocking the worker.
//
// Why a mutex for the config and a seqlock for the diagnostics: a submission is rare (a slider
// moved) and the worker only try_locks it, so a UI thread holding it never stalls a sample; the
// diagnostics are written every sample and read every frame, so they take the same lock-free
// seqlock hand-off as the states (arm_state.hpp).
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>
#include <optional>
#include <type_traits>
#include <vector>

#include "armtracker/filter/filter_factory.hpp"
#include "armtracker/filter/mag_trust.hpp"
#include "armtracker/filter/robust_ukf.hpp"

namespace armtracker::pipeline {

class LiveArmTracker;
struct ArmState;
struct RawSample;

// One sample's filter facts. Plain data (trivially copyable) so the seqlock can carry it.
struct FilterDiagnosticsSample {
  std::uint64_t sample_counter = 0;  // the ArmState it belongs to
  double t_s = 0.0;                  // sample time, s (ArmState::t_s)
  // Normalised innovation squared of the accelerometer (gravity direction, 2 dof: the unit
  // vector's radial residual is second order) and of the magnetometer heading (1 dof); NaN
  // when that update did not run this sample or the filter does not report it. The paper
  // filter's joint NIS goes into accel_nis with its row count in paper_rows.
  double accel_nis = std::numeric_limits<double>::quiet_NaN();
  double mag_nis = std::numeric_limits<double>::quiet_NaN();
  double heading_innovation_rad = std::numeric_limits<double>::quiet_NaN();
  int paper_rows = 0;
  MagTrust mag_trust = MagTrust::kNotReported;  // filter/mag_trust.hpp
  bool at_rest = false;
  // The raw readings as the worker received them: sensor frame, SI units.
  std::array<double, 3> gyro_sensor_rad_s{};
  std::array<double, 3> accel_sensor_mps2{};
  std::array<double, 3> mag_sensor_ut{};
  double pot_counts = std::numeric_limits<double>::quiet_NaN();  // NaN = no reading
  // Upper-arm orientation published with this sample (ArmState::q_G_from_upperarm), w x y z.
  std::array<double, 4> q_G_from_upperarm_wxyz{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> wrist_G_m{};  // ArmState::wrist_G_m (eq. (6)), m
  // The source's truth for this sample (RawSample::truth: the simulator, a recording with
  // truth), in the same frame G as the estimate above; has_truth false = none.
  bool has_truth = false;
  std::array<double, 4> truth_q_G_from_upperarm_wxyz{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> truth_wrist_G_m{};  // m
  // The filter config version in force for this sample (0 = the pipeline's own params).
  std::uint64_t config_version = 0;
};

// The NIS a robust filter's update reports, NaN where that update did not run: the accelerometer
// when its correction was used, the heading when it was used or gated (a gated update has its
// NIS, above the gate, too: leaving it out would hide a noise so small that every update is
// gated away). One rule for the live diagnostics and auto-tune's evaluation (tuning/autotune.hpp).
struct ReportedNis {
  double accel_nis = std::numeric_limits<double>::quiet_NaN();
  double mag_nis = std::numeric_limits<double>::quiet_NaN();
};
inline ReportedNis reportedNis(const RobustUkfDiagnostics& d) {
  ReportedNis r;
  if (d.accel_used && std::isfinite(d.accel_nis)) r.accel_nis = d.accel_nis;
  if ((d.mag_used || d.mag_nis > 0.0) && std::isfinite(d.mag_nis)) r.mag_nis = d.mag_nis;
  return r;
}

// A ring of seqlock slots for a trivially copyable T: push() from one producer, snapshot()
// from any thread; the same scheme as HistoryRing (arm_state.hpp), payload as relaxed atomic
// 64-bit words, so it is free of data races in the C++ memory model.
template <class T>
class SeqlockRing {
  static_assert(std::is_trivially_copyable_v<T>);
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;
  struct Slot {
    std::atomic<std::uint64_t> sequence{0};
    std::array<std::atomic<std::uint64_t>, kWords> words{};
  };

 public:
  explicit SeqlockRing(std::size_t capacity) : slots_(capacity < 1 ? 1 : capacity) {}
  std::size_t capacity() const { return slots_.size(); }
  void push(const T& value) {
    const std::uint64_t n = pushed_.load(std::memory_order_relaxed);
    Slot& slot = slots_[n % slots_.size()];
    std::array<std::uint64_t, kWords> raw{};
    std::memcpy(raw.data(), &value, sizeof(T));
    const std::uint64_t seq = slot.sequence.load(std::memory_order_relaxed);
    slot.sequence.store(seq + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) slot.words[i].store(raw[i], std::memory_order_relaxed);
    slot.sequence.store(seq + 2, std::memory_order_release);
    pushed_.store(n + 1, std::memory_order_release);
  }
  // The newest `max_items` values, oldest first, into `out` (cleared first). A slot being
  // overwritten during the copy is skipped: it no longer belongs to the window.
  std::size_t snapshot(std::vector<T>& out, std::size_t max_items) const {
    out.clear();
    const std::uint64_t pushed = pushed_.load(std::memory_order_acquire);
    const std::uint64_t count = std::min<std::uint64_t>({pushed, max_items, slots_.size()});
    for (std::uint64_t k = pushed - count; k < pushed; ++k) {
      const Slot& slot = slots_[k % slots_.size()];
      std::array<std::uint64_t, kWords> raw{};
      const std::uint64_t before = slot.sequence.load(std::memory_order_acquire);
      if (before & 1u) continue;
      for (std::size_t i = 0; i < kWords; ++i) raw[i] = slot.words[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      if (slot.sequence.load(std::memory_order_relaxed) != before) continue;
      // Written as the (k+1)-th push only if its generation matches: seq = 2 · (k / cap + 1).
      if (before != 2 * (k / slots_.size() + 1)) continue;
      T value;
      std::memcpy(static_cast<void*>(&value), raw.data(), sizeof(T));  // trivially copyable (asserted)
      out.push_back(value);
    }
    return out.size();
  }

 private:
  std::vector<Slot> slots_;
  std::atomic<std::uint64_t> pushed_{0};
};

// The pipeline's tuning hand-off. submit() from any thread; applyTo() and publish() from the
// worker only; diagnostics() from any thread.
class TuningChannel {
 public:
  // Diagnostics kept for plots. 4096 samples = 41 s at 100 Hz.
  static constexpr std::size_t kDiagnosticsCapacity = 4096;
  TuningChannel() : ring_(kDiagnosticsCapacity) {}
  // Validates the config (throws std::invalid_argument naming the field) and queues it; a
  // later submission replaces one the worker has not applied yet. Returns its version (1, 2, …).
  std::uint64_t submit(const FilterConfig& config);
  std::uint64_t appliedVersion() const { return applied_version_.load(); }
  // Worker: if a config newer than `seen_version` is queued (and the lock is free right now),
  // gives it to the tracker (LiveArmTracker::setFilterConfig, which keeps the filter's state)
  // and updates seen_version. A fresh tracker passes seen_version = 0 so the newest
  // submission applies after a restart too.
  void applyTo(LiveArmTracker& tracker, std::uint64_t& seen_version);
  void publish(const LiveArmTracker& tracker, const ArmState& state, const RawSample& sample,
               std::uint64_t config_version);
  std::size_t diagnostics(std::vector<FilterDiagnosticsSample>& out, std::size_t max_items) const {
    return ring_.snapshot(out, max_items);
  }

 private:
  std::mutex mutex_;
  std::optional<FilterConfig> pending_;  // the newest submission, under mutex_
  std::atomic<std::uint64_t> submitted_version_{0};
  std::atomic<std::uint64_t> applied_version_{0};
  SeqlockRing<FilterDiagnosticsSample> ring_;
};

}  // namespace armtracker::pipeline
