#include "armtracker/io/recorder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "armtracker/conventions.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/text_file.hpp"

namespace armtracker::io {

namespace {

constexpr const char* kEstimateColumns =
    ",est_q_w,est_q_x,est_q_y,est_q_z,est_elbow_deg,est_elbow_x,est_elbow_y,est_elbow_z,"
    "est_wrist_x,est_wrist_y,est_wrist_z,status,link_lost_frames,link_crc_failures";

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

void RecorderParams::validate() const {
  const auto check = [](bool ok, const char* field, double value, const char* range) {
    if (!ok) throw std::invalid_argument(std::string("RecorderParams.") + field + " = " + std::to_string(value) + ", expected " + range);
  };
  check(write_interval_s >= 0.001 && write_interval_s <= 1.0, "write_interval_s", write_interval_s, "[0.001, 1]");
  check(sync_interval_s >= 0.01 && sync_interval_s <= 60.0, "sync_interval_s", sync_interval_s, "[0.01, 60]");
  check(queue_capacity >= 1 && queue_capacity <= 10'000'000, "queue_capacity", static_cast<double>(queue_capacity), "[1, 1e7]");
  if (file.empty()) throw std::invalid_argument("RecorderParams.file is empty, expected a path");
}

Recorder::Recorder(RecorderParams params) : params_(std::move(params)) {
  params_.validate();
  const long page = ::sysconf(_SC_PAGESIZE);
  if (page > 0) page_bytes_ = static_cast<std::size_t>(page);
  queue_.reserve(256);
  fd_ = ::open(params_.file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    fail("cannot open for writing", errno);
    return;
  }
  last_sync_ = std::chrono::steady_clock::now();
  writer_ = std::thread([this] { writerLoop(); });
}

Recorder::~Recorder() { close(); }

void Recorder::append(const RecordRow& row) noexcept {
  bool wake = false;
  {
    const std::lock_guard lock(mutex_);
    if (status_.failed || stopping_ || queue_.size() >= params_.queue_capacity) {
      ++status_.rows_dropped;
      return;
    }
    try {
      queue_.push_back(row);
    } catch (...) {  // out of memory: lose the row, keep tracking
      ++status_.rows_dropped;
      return;
    }
    ++status_.rows_queued;
    wake = queue_.size() * 2 >= params_.queue_capacity;  // half full: write now
  }
  if (wake) wake_.notify_one();
}

void Recorder::close() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (writer_.joinable()) writer_.join();
  if (fd_ >= 0) {
    syncFile();
    if (::close(fd_) != 0) fail("cannot close", errno);
    fd_ = -1;
  }
}

RecorderStatus Recorder::status() const {
  const std::lock_guard lock(mutex_);
  return status_;
}

void Recorder::fail(const std::string& what, int error_number) {
  const std::lock_guard lock(mutex_);
  if (status_.failed) return;
  status_.failed = true;
  status_.error = what + " '" + params_.file.string() + "': " + std::strerror(error_number);
  status_.rows_dropped += queue_.size();
  queue_.clear();
}

void Recorder::writerLoop() {
  std::vector<RecordRow> batch;
  batch.reserve(256);
  for (;;) {
    bool stopping = false;
    {
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, seconds(params_.write_interval_s), [&] { return stopping_; });
      batch.swap(queue_);
      stopping = stopping_;
    }
    bool failed = false;
    {
      const std::lock_guard lock(mutex_);
      failed = status_.failed;
    }
    if (!failed && !batch.empty()) writeRows(batch);
    batch.clear();
    if (unsynced_ && std::chrono::steady_clock::now() - last_sync_ >= seconds(params_.sync_interval_s)) syncFile();
    if (stopping) return;
  }
}

void Recorder::writeRows(const std::vector<RecordRow>& rows) {
  chunk_.clear();
  std::uint64_t written = 0, in_chunk = 0, rejected = 0;
  const std::uint64_t bytes_before = file_bytes_;
  const auto flush = [&] {
    if (!writeChunk(chunk_)) return false;
    chunk_.clear();
    written += in_chunk;
    in_chunk = 0;
    return true;
  };
  // Adds one whole line (a data row, or the header); false once a write failed.
  const auto emit = [&](const std::string& line, bool is_row) {
    // A line that would cross a page boundary of the file goes to the next page; the rest
    // of this one becomes a blank line (header: no write(2) crosses a page boundary).
    const std::size_t in_page = static_cast<std::size_t>(file_bytes_ % page_bytes_) + chunk_.size();
    const std::size_t room = page_bytes_ - in_page;
    if (line.size() > room && line.size() <= page_bytes_) {
      chunk_.append(room - 1, ' ');
      chunk_ += '\n';
      if (!flush()) return false;
    }
    chunk_ += line;
    if (is_row) ++in_chunk;
    return static_cast<std::size_t>(file_bytes_ % page_bytes_) + chunk_.size() < page_bytes_ || flush();
  };
  bool ok = true;
  if (!header_written_) {
    const RecordRow& first = rows.front();
    with_pot_ = first.pot_counts.has_value();
    with_elbow_ = first.elbow_measured_rad.has_value();
    line_ = "# armtracker live recording (recording format + est_*, status, link_* columns; docs/streaming-and-formats.md)\n";
    line_ += "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z";
    if (with_pot_) line_ += ",pot_raw";
    if (with_elbow_) line_ += ",elbow_deg";
    line_ += kEstimateColumns;
    line_ += '\n';
    ok = emit(line_, false);
    header_written_ = ok;
  }
  for (std::size_t i = 0; ok && i < rows.size(); ++i) {
    const RecordRow& r = rows[i];
    // The format's pot_raw is whole ADC counts in [0, 65535] (arm_recording.hpp); a row
    // without a usable value for a column the header has cannot be written.
    const bool pot_ok = !with_pot_ || (r.pot_counts && *r.pot_counts >= 0.0 && *r.pot_counts <= 65535.0);
    if (!pot_ok || (with_elbow_ && !r.elbow_measured_rad)) {
      ++rejected;
      continue;
    }
    if (r.yaw_reset) {
      ok = emit(yawResetLine(r.t_s), false);
      if (!ok) break;
    }
    formatRow(r);
    ok = emit(line_, true);
  }
  if (ok && !chunk_.empty()) ok = flush();
  const std::lock_guard lock(mutex_);
  status_.rows_written += written;
  status_.rows_rejected += rejected;
  // Rows of the batch that did not reach the file (a write failed part-way).
  if (!ok) status_.rows_dropped += rows.size() - rejected - written;
  status_.bytes_written += file_bytes_ - bytes_before;
}

void Recorder::formatRow(const RecordRow& r) {
  line_.clear();
  appendCsvNumber(line_, r.t_s);
  for (const Eigen::Vector3d* v : {&r.gyro_sensor_rad_s, &r.accel_sensor_mps2, &r.mag_sensor_ut}) {
    for (int k = 0; k < 3; ++k) appendCsvNumber(line_ += ',', (*v)(k));
  }
  if (with_pot_) appendCsvNumber(line_ += ',', std::round(*r.pot_counts));
  if (with_elbow_) appendCsvNumber(line_ += ',', *r.elbow_measured_rad * kDegPerRad);
  const Eigen::Quaterniond& q = r.est_q_G_from_upperarm;
  for (const double c : {q.w(), q.x(), q.y(), q.z()}) appendCsvNumber(line_ += ',', c);
  appendCsvNumber(line_ += ',', r.est_elbow_rad * kDegPerRad);
  for (int k = 0; k < 3; ++k) appendCsvNumber(line_ += ',', r.est_elbow_G_m(k));
  for (int k = 0; k < 3; ++k) appendCsvNumber(line_ += ',', r.est_wrist_G_m(k));
  (line_ += ',') += std::to_string(r.status);
  (line_ += ',') += std::to_string(r.link_lost_frames);
  (line_ += ',') += std::to_string(r.link_crc_failures);
  line_ += '\n';
}

bool Recorder::writeChunk(const std::string& chunk) {
  std::size_t done = 0;
  while (done < chunk.size()) {
    const ssize_t n = ::write(fd_, chunk.data() + done, chunk.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error_number = n < 0 ? errno : EIO;
      // Cut a part-written chunk back to the last whole line, so the file stays readable.
      if (done != 0 && ::ftruncate(fd_, static_cast<off_t>(file_bytes_)) == 0) {
        ::lseek(fd_, static_cast<off_t>(file_bytes_), SEEK_SET);
      }
      fail("cannot write", error_number);
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  file_bytes_ += chunk.size();
  unsynced_ = true;
  return true;
}

void Recorder::syncFile() {
  if (fd_ < 0 || !unsynced_) return;
  unsynced_ = false;
  last_sync_ = std::chrono::steady_clock::now();
  // EINVAL: a file that cannot be synced (a pipe, /dev/null); not an error for the data.
  if (::fdatasync(fd_) != 0 && errno != EINVAL && errno != EROFS) {
    fail("cannot sync", errno);
    return;
  }
  const std::lock_guard lock(mutex_);
  ++status_.syncs;
}

}  // namespace armtracker::io
