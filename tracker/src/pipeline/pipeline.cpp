#include "armtracker/pipeline/pipeline.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "armtracker/pipeline/live_arm_tracker.hpp"

namespace armtracker::pipeline {

namespace {

void addLinkStats(LinkStats& sum, const LinkStats& more) {
  sum.bytes += more.bytes;
  sum.frames_ok += more.frames_ok;
  sum.crc_failures += more.crc_failures;
  sum.framing_errors += more.framing_errors;
  sum.implausible += more.implausible;
  sum.resyncs += more.resyncs;
  sum.lost_frames += more.lost_frames;
  sum.tracker_dropped += more.tracker_dropped;
  sum.reconnects += more.reconnects;
  sum.disconnects += more.disconnects;
  sum.connected = more.connected;
  if (more.um7) sum.um7 = more.um7;  // a state, not a count: the newest
}

std::uint64_t rejectedReadings(const RejectionCounts& r) { return r.bad_time + r.bad_gyro + r.bad_accel + r.bad_mag; }

// Arrival → publish latencies of the last kCount samples; percentiles by nth_element.
class LatencyWindow {
 public:
  static constexpr std::size_t kCount = 1024;
  void add(double latency_us) {
    values_[next_++ % kCount] = latency_us;
    filled_ = std::min(filled_ + 1, kCount);
  }
  // p in [0, 1]: the value at rank floor(p · (n − 1)) of the sorted window.
  double percentile(double p) {
    if (filled_ == 0) return 0.0;
    scratch_.assign(values_.begin(), values_.begin() + static_cast<std::ptrdiff_t>(filled_));
    const auto rank = static_cast<std::ptrdiff_t>(p * static_cast<double>(filled_ - 1));
    std::nth_element(scratch_.begin(), scratch_.begin() + rank, scratch_.end());
    return scratch_[static_cast<std::size_t>(rank)];
  }

 private:
  std::array<double, kCount> values_{};
  std::vector<double> scratch_;
  std::size_t next_ = 0;
  std::size_t filled_ = 0;
};

}  // namespace

void PipelineParams::validate() const {
  tracking.validate();
  if (history_capacity < 1 || history_capacity > 10'000'000) {
    throw std::invalid_argument("PipelineParams.history_capacity = " + std::to_string(history_capacity) +
                                ", expected [1, 1e7] states");
  }
  if (link_lost_after.count() <= 0) throw std::invalid_argument("PipelineParams.link_lost_after must be > 0 ms");
  if (stall_after.count() <= 0) throw std::invalid_argument("PipelineParams.stall_after must be > 0 ms");
  if (max_restarts < 0 || max_restarts > 1000) {
    throw std::invalid_argument("PipelineParams.max_restarts = " + std::to_string(max_restarts) + ", expected [0, 1000]");
  }
  if (restart_delay.count() < 0) throw std::invalid_argument("PipelineParams.restart_delay must be >= 0 ms");
}

struct Pipeline::Shared {
  explicit Shared(std::size_t capacity) : history(capacity) {}
  StateSlot latest;
  HistoryRing history;
  std::atomic<std::uint64_t> samples{0};
  std::atomic<std::uint64_t> rejected{0};
  std::atomic<std::uint64_t> filter_resets{0};
  std::atomic<std::uint64_t> restarts{0};
  std::atomic<double> rate_hz{0.0};
  std::atomic<double> latency_p50_us{0.0};
  std::atomic<double> latency_p99_us{0.0};
  std::atomic<double> latency_max_us{0.0};
  std::atomic<TrackingStatus> status{TrackingStatus::kNoData};
  std::atomic<Clock::rep> heartbeat{0};
  // Text and the link counters: readers lock briefly; the worker only try_locks, so it never
  // waits for a reader.
  mutable std::mutex mutex;
  std::string source;
  std::string last_error;
  LinkStats link_before{};  // summed over the sources of earlier restarts
  LinkStats link_now{};
};

Pipeline::Pipeline(PipelineParams params, SourceFactory make_source)
    : params_(std::move(params)), make_source_(std::move(make_source)) {
  params_.validate();
  if (!make_source_) throw std::invalid_argument("Pipeline: no source factory");
  shared_ = std::make_unique<Shared>(params_.history_capacity);
}

Pipeline::~Pipeline() { stop(); }

void Pipeline::start() {
  if (supervisor_.joinable()) return;
  stop_requested_.store(false);
  finished_.store(false);
  supervisor_ = std::thread([this] { supervise(); });
}

void Pipeline::stop() {
  if (!supervisor_.joinable()) return;
  stop_requested_.store(true);
  supervisor_.join();
}

ArmState Pipeline::latest() const {
  ArmState state;
  shared_->latest.read(state);
  return state;
}

std::size_t Pipeline::history(std::vector<ArmState>& out, std::size_t max_states) const {
  return shared_->history.snapshot(out, max_states);
}

std::size_t Pipeline::historySeconds(std::vector<ArmState>& out, double window_s) const {
  return shared_->history.snapshotSeconds(out, window_s);
}

PipelineStats Pipeline::stats() const {
  PipelineStats s;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    s.link = shared_->link_before;
    addLinkStats(s.link, shared_->link_now);
    s.source = shared_->source;
    s.last_error = shared_->last_error;
  }
  s.samples = shared_->samples.load();
  s.rejected_readings = shared_->rejected.load();
  s.filter_resets = shared_->filter_resets.load();
  s.worker_restarts = shared_->restarts.load();
  s.sample_rate_hz = shared_->rate_hz.load();
  s.latency_p50_us = shared_->latency_p50_us.load();
  s.latency_p99_us = shared_->latency_p99_us.load();
  s.latency_max_us = shared_->latency_max_us.load();
  s.status = shared_->status.load();
  return s;
}

void Pipeline::supervise() {
  int failures_in_row = 0;
  while (!stop_requested_.load()) {
    std::unique_ptr<SampleSource> source;
    std::string error;
    const Clock::time_point started = Clock::now();
    try {
      source = make_source_();
      if (!source) throw std::runtime_error("the source factory returned no source");
    } catch (const std::exception& e) {
      error = std::string("opening the source: ") + e.what();
    }
    if (source) {
      {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        shared_->source = source->describe();
        shared_->link_now = LinkStats{};
      }
      std::atomic<bool> done{false};
      shared_->heartbeat.store(Clock::now().time_since_epoch().count());
      std::thread worker([&] {
        try {
          work(*source);
        } catch (const std::exception& e) {
          error = e.what();
        } catch (...) {
          error = "unknown exception";
        }
        done.store(true);
      });
      bool stall_reported = false;
      while (!done.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const Clock::time_point beat{Clock::duration(shared_->heartbeat.load())};
        if (!stall_reported && Clock::now() - beat > params_.stall_after) {
          stall_reported = true;
          std::lock_guard<std::mutex> lock(shared_->mutex);
          shared_->last_error = "worker stalled: no heartbeat for " +
                                std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - beat).count()) +
                                " ms (" + shared_->source + ")";
        }
      }
      worker.join();
      std::lock_guard<std::mutex> lock(shared_->mutex);
      shared_->link_now = source->linkStats();
      addLinkStats(shared_->link_before, shared_->link_now);
      shared_->link_now = LinkStats{};
    }
    if (error.empty() || stop_requested_.load()) return;  // stopped, or a finite source ended
    {
      std::lock_guard<std::mutex> lock(shared_->mutex);
      shared_->last_error = error;
    }
    if (Clock::now() - started > std::chrono::seconds(5)) failures_in_row = 0;
    if (++failures_in_row > params_.max_restarts) {
      ArmState failed = latest();
      failed.status = TrackingStatus::kFailed;
      failed.publish_time = Clock::now();
      shared_->latest.write(failed);
      shared_->status.store(TrackingStatus::kFailed);
      if (params_.on_status) params_.on_status(failed);  // the worker has been joined
      return;
    }
    shared_->restarts.fetch_add(1);
    const Clock::time_point resume = Clock::now() + params_.restart_delay;
    while (!stop_requested_.load() && Clock::now() < resume) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void Pipeline::work(SampleSource& source) {
  LiveArmTracker tracker(params_.tracking);
  std::uint64_t config_version = 0;  // live tuning: the submitted config this tracker has
  LatencyWindow latencies;
  ArmState last = latest();
  std::uint64_t rejected_before = shared_->rejected.load();
  std::uint64_t resets_before = shared_->filter_resets.load();
  Clock::time_point last_sample_time = Clock::now();
  Clock::time_point rate_window_start = last_sample_time;
  std::uint64_t rate_window_samples = 0;
  std::uint64_t since_percentiles = 0;
  const auto publish_percentiles = [&] {
    shared_->latency_p50_us.store(latencies.percentile(0.50));
    shared_->latency_p99_us.store(latencies.percentile(0.99));
  };
  RawSample sample;
  while (!stop_requested_.load()) {
    shared_->heartbeat.store(Clock::now().time_since_epoch().count());
    tuning_->applyTo(tracker, config_version);  // between two samples, never inside one
    const SourceResult result = source.next(sample, std::chrono::milliseconds(50));
    if (shared_->mutex.try_lock()) {
      shared_->link_now = source.linkStats();
      shared_->mutex.unlock();
    }
    if (result == SourceResult::kEnd) {
      publish_percentiles();
      finished_.store(true);
      return;
    }
    if (result != SourceResult::kSample) {
      if (result == SourceResult::kTimeout && last.status != TrackingStatus::kLinkLost &&
          Clock::now() - last_sample_time > params_.link_lost_after) {
        last.status = TrackingStatus::kLinkLost;
        last.publish_time = Clock::now();
        shared_->latest.write(last);
        shared_->status.store(last.status);
        shared_->rate_hz.store(0.0);
      }
      if (result == SourceResult::kTimeout && last.status == TrackingStatus::kLinkLost && params_.on_status) {
        params_.on_status(last);
      }
      continue;
    }
    if (sample.restart) {
      rejected_before += rejectedReadings(tracker.rejections());
      resets_before += tracker.divergenceResets();
      tracker.reset();
    }
    if (yaw_reset_requested_.exchange(false)) sample.yaw_reset = true;
    ArmState state = tracker.update(sample);
    state.sample_counter = shared_->samples.load(std::memory_order_relaxed) + 1;
    state.arrival_time = sample.arrival_time;
    state.publish_time = Clock::now();
    // History first: a reader that calls latest() and then history() must find the state
    // latest() gave in the history (the other order let it see sample N while the history
    // still ended at N − 1).
    shared_->history.push(state);
    shared_->latest.write(state);
    tuning_->publish(tracker, state, sample, config_version);
    shared_->samples.store(state.sample_counter);
    shared_->status.store(state.status);
    shared_->rejected.store(rejected_before + rejectedReadings(tracker.rejections()));
    shared_->filter_resets.store(resets_before + tracker.divergenceResets());
    last = state;
    last_sample_time = state.publish_time;

    const double latency_us = std::chrono::duration<double, std::micro>(state.publish_time - state.arrival_time).count();
    latencies.add(latency_us);
    if (latency_us > shared_->latency_max_us.load()) shared_->latency_max_us.store(latency_us);
    if (++since_percentiles >= 64) {
      since_percentiles = 0;
      publish_percentiles();
    }
    ++rate_window_samples;
    const double window_s = std::chrono::duration<double>(state.publish_time - rate_window_start).count();
    if (window_s >= 1.0) {
      shared_->rate_hz.store(static_cast<double>(rate_window_samples) / window_s);
      rate_window_start = state.publish_time;
      rate_window_samples = 0;
    }
    if (params_.on_state) params_.on_state(state, sample);
  }
  publish_percentiles();
}

}  // namespace armtracker::pipeline
