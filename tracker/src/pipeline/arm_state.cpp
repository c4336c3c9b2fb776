#include "armtracker/pipeline/arm_state.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace armtracker::pipeline {

const char* trackingStatusName(TrackingStatus status) {
  switch (status) {
    case TrackingStatus::kNoData: return "no data";
    case TrackingStatus::kInitialising: return "initialising (hold the T-pose)";
    case TrackingStatus::kTracking: return "tracking";
    case TrackingStatus::kLinkLost: return "link lost";
    case TrackingStatus::kFailed: return "failed";
  }
  return "?";
}

namespace {

using Words = std::array<std::uint64_t, StateSlot::kWords>;

std::uint64_t word(double value) { return std::bit_cast<std::uint64_t>(value); }
double number(std::uint64_t w) { return std::bit_cast<double>(w); }
std::uint64_t word(Clock::time_point t) { return static_cast<std::uint64_t>(t.time_since_epoch().count()); }
Clock::time_point timePoint(std::uint64_t w) {
  return Clock::time_point(Clock::duration(static_cast<Clock::rep>(w)));
}

Words pack(const ArmState& s) {
  return {s.sample_counter,
          word(s.t_s),
          static_cast<std::uint64_t>(s.status),
          word(s.q_G_from_upperarm.w()),
          word(s.q_G_from_upperarm.x()),
          word(s.q_G_from_upperarm.y()),
          word(s.q_G_from_upperarm.z()),
          word(s.q_enu_from_imu.w()),
          word(s.q_enu_from_imu.x()),
          word(s.q_enu_from_imu.y()),
          word(s.q_enu_from_imu.z()),
          word(s.elbow_rad),
          word(s.elbow_G_m.x()),
          word(s.elbow_G_m.y()),
          word(s.elbow_G_m.z()),
          word(s.wrist_G_m.x()),
          word(s.wrist_G_m.y()),
          word(s.wrist_G_m.z()),
          static_cast<std::uint64_t>(s.tpose_status),
          word(s.upper_arm_elevation_rad),
          s.yaw_resets,
          static_cast<std::uint64_t>(s.yaw_reset),
          word(s.last_yaw_reset_t_s),
          word(s.heading_std_rad),
          word(s.tilt_std_rad),
          word(s.arrival_time),
          word(s.publish_time)};
}

ArmState unpack(const Words& w) {
  ArmState s;
  s.sample_counter = w[0];
  s.t_s = number(w[1]);
  s.status = static_cast<TrackingStatus>(w[2]);
  s.q_G_from_upperarm = Eigen::Quaterniond(number(w[3]), number(w[4]), number(w[5]), number(w[6]));
  s.q_enu_from_imu = Eigen::Quaterniond(number(w[7]), number(w[8]), number(w[9]), number(w[10]));
  s.elbow_rad = number(w[11]);
  s.elbow_G_m = Eigen::Vector3d(number(w[12]), number(w[13]), number(w[14]));
  s.wrist_G_m = Eigen::Vector3d(number(w[15]), number(w[16]), number(w[17]));
  s.tpose_status = static_cast<calibration::TPoseWindowStatus>(w[18]);
  s.upper_arm_elevation_rad = number(w[19]);
  s.yaw_resets = w[20];
  s.yaw_reset = w[21] != 0;
  s.last_yaw_reset_t_s = number(w[22]);
  s.heading_std_rad = number(w[23]);
  s.tilt_std_rad = number(w[24]);
  s.arrival_time = timePoint(w[25]);
  s.publish_time = timePoint(w[26]);
  return s;
}

}  // namespace

void StateSlot::write(const ArmState& state) {
  const Words w = pack(state);
  const std::uint64_t sequence = sequence_.load(std::memory_order_relaxed);
  sequence_.store(sequence + 1, std::memory_order_relaxed);
  // The odd count must be visible before any payload word changes.
  std::atomic_thread_fence(std::memory_order_release);
  for (std::size_t i = 0; i < kWords; ++i) words_[i].store(w[i], std::memory_order_relaxed);
  sequence_.store(sequence + 2, std::memory_order_release);
}

bool StateSlot::read(ArmState& out, int max_attempts) const {
  std::uint64_t writes = 0;
  return read(out, writes, max_attempts);
}

bool StateSlot::read(ArmState& out, std::uint64_t& writes, int max_attempts) const {
  Words w;
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    const std::uint64_t before = sequence_.load(std::memory_order_acquire);
    if (before & 1u) continue;  // a write is in progress
    for (std::size_t i = 0; i < kWords; ++i) w[i] = words_[i].load(std::memory_order_relaxed);
    // Payload loads must complete before the second look at the count.
    std::atomic_thread_fence(std::memory_order_acquire);
    if (sequence_.load(std::memory_order_relaxed) == before) {
      out = unpack(w);
      writes = before / 2;
      return true;
    }
  }
  return false;
}

HistoryRing::HistoryRing(std::size_t capacity) : slots_(capacity) {
  if (capacity == 0) throw std::invalid_argument("HistoryRing: capacity = 0, expected at least 1 state");
}

void HistoryRing::push(const ArmState& state) {
  const std::uint64_t n = pushed_.load(std::memory_order_relaxed);
  slots_[n % slots_.size()].write(state);
  pushed_.store(n + 1, std::memory_order_release);
}

std::size_t HistoryRing::snapshot(std::vector<ArmState>& out, std::size_t max_states) const {
  out.clear();
  const std::uint64_t pushed = pushed_.load(std::memory_order_acquire);
  const std::uint64_t count = std::min<std::uint64_t>({pushed, max_states, slots_.size()});
  out.reserve(count);
  ArmState state;
  std::uint64_t writes = 0;
  for (std::uint64_t k = pushed - count; k < pushed; ++k) {
    // Push k is the slot's (k / capacity + 1)-th write. A slot the producer has refilled
    // since holds a newer state than the window asked for: skip it, so the snapshot stays
    // in push order.
    if (!slots_[k % slots_.size()].read(state, writes)) continue;
    if (writes != k / slots_.size() + 1) continue;
    out.push_back(state);
  }
  return out.size();
}

std::size_t HistoryRing::snapshotSeconds(std::vector<ArmState>& out, double window_s) const {
  snapshot(out, slots_.size());
  if (out.empty()) return 0;
  const double newest_t_s = out.back().t_s;
  std::size_t first = out.size() - 1;
  while (first > 0 && newest_t_s - out[first - 1].t_s <= window_s && out[first - 1].t_s <= newest_t_s) --first;
  out.erase(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(first));
  return out.size();
}

}  // namespace armtracker::pipeline
