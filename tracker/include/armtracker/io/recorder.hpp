#pragma once
// The live recorder: writes the stream (raw sensors, potentiometer, estimated state, link
// status) in the project's recording format (arm_recording.hpp) while tracking, so that
// readArmRecording — and therefore `armtracker track`, `export` and the replay source — read
// it back, and a crash loses at most the last fraction of a second.
//
// Columns: the recording format's t, gyr_x..z, acc_x..z, mag_x..z, then pot_raw and/or
// elbow_deg when the first row has them, then columns the reader does not know and so skips
// (csv_table.hpp: unrequested columns are only counted):
//   est_q_w, est_q_x, est_q_y, est_q_z   the tracker's q_G_from_upperarm
//   est_elbow_deg                        its elbow flexion, deg
//   est_elbow_x, _y, _z, est_wrist_x, _y, _z   its positions in G, m
//   status                               tracking status code (0 no data, 1 initialising,
//                                        2 tracking, 3 link lost, 4 failed; pose_datagram.hpp)
//   link_lost_frames, link_crc_failures  the link's running counters
// preceded by one '#' comment line naming the format. A row whose sample was a yaw reset
// (RecordRow::yaw_reset) is preceded by its "# yaw_reset t_s=T" line (arm_recording.hpp), so
// `track --in` and a replay of the file re-align G at the same sample. Numbers are written
// exactly (appendCsvNumber: shortest text that reads back bit for bit).
//
// Crash safety. append() only queues the row (a mutex held for a vector push); a writer
// thread formats the rows and hands them to the kernel with write(2) at least every
// `write_interval_s` (default 0.1 s) and calls fdatasync(2) at least every `sync_interval_s`
// (default 1 s). So
//   - kill -9 of the process loses only rows not yet written: ≤ write_interval_s of samples
//     while the disk keeps up (what reached the page cache survives the process);
//   - a power loss loses ≤ sync_interval_s + one fdatasync.
// The file never ends in a torn line: Linux copies a write(2) into a regular file page by
// page and a fatal signal can stop it only between pages (generic_perform_write), so no
// write(2) here crosses a page boundary of the file: when the next line would, the rest of
// the page is filled with spaces and a '\n' — a blank line, which the reader skips. A write
// that fails part-way (a full disk) is cut back to its last whole line with ftruncate(2).
//
// Errors never throw and never stop the caller's tracking: a file that cannot be opened, a
// full disk, an I/O error are reported once in status() (the first error, naming the file
// and errno's text); recording stops and later rows are counted as dropped.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

namespace armtracker::io {

struct RecordRow {
  double t_s = 0.0;
  Eigen::Vector3d gyro_sensor_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sensor_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d mag_sensor_ut = Eigen::Vector3d::Zero();
  std::optional<double> pot_counts;          // ADC counts in [0, 65535]; written rounded
  std::optional<double> elbow_measured_rad;  // a measured elbow angle, if the source has one
  Eigen::Quaterniond est_q_G_from_upperarm = Eigen::Quaterniond::Identity();
  double est_elbow_rad = 0.0;
  Eigen::Vector3d est_elbow_G_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d est_wrist_G_m = Eigen::Vector3d::Zero();
  int status = 0;  // tracking status code (header)
  bool yaw_reset = false;  // the tracker re-aligned G's heading at this sample (ArmState::yaw_reset)
  std::uint64_t link_lost_frames = 0;
  std::uint64_t link_crc_failures = 0;
};

struct RecorderParams {
  std::filesystem::path file;  // created or truncated
  // Longest a queued row waits before write(2), s. Default 0.1. Range [0.001, 1].
  double write_interval_s = 0.1;
  // Longest between fdatasync(2) calls while rows arrive, s. Default 1. Range [0.01, 60].
  double sync_interval_s = 1.0;
  // Rows queued but not yet written before append() drops rows (a disk that stalls).
  // Default 6000 (60 s at 100 Hz). Range [1, 1e7].
  std::size_t queue_capacity = 6000;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct RecorderStatus {
  bool failed = false;        // an error stopped the recording
  std::string error;          // the first error, "cannot write 'FILE': No space left on device"
  std::uint64_t rows_queued = 0;    // append() calls accepted
  std::uint64_t rows_written = 0;   // rows handed to the kernel
  std::uint64_t rows_dropped = 0;   // rows lost to a full queue or after a failure
  std::uint64_t rows_rejected = 0;  // rows without a usable pot/elbow value for a column the header has
  std::uint64_t bytes_written = 0;
  std::uint64_t syncs = 0;          // fdatasync calls that succeeded
};

class Recorder {
 public:
  // Validates params (std::invalid_argument: a programmer's mistake), opens the file and
  // starts the writer thread. A file that cannot be opened is reported in status(), not thrown.
  explicit Recorder(RecorderParams params);
  // Writes what is queued, syncs and closes (close()).
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Queues one row; never blocks on I/O, never throws.
  void append(const RecordRow& row) noexcept;
  // Writes every queued row, fdatasyncs, closes the file and joins the writer. Idempotent.
  void close();
  RecorderStatus status() const;

 private:
  void writerLoop();
  void writeRows(const std::vector<RecordRow>& rows);
  void formatRow(const RecordRow& row);  // into line_
  bool writeChunk(const std::string& chunk);
  void fail(const std::string& what, int error_number);
  void syncFile();

  RecorderParams params_;
  int fd_ = -1;
  std::size_t page_bytes_ = 4096;
  std::uint64_t file_bytes_ = 0;  // whole lines written so far (the writer's)
  bool header_written_ = false;
  bool with_pot_ = false, with_elbow_ = false;
  std::string line_, chunk_;      // the writer's buffers
  std::chrono::steady_clock::time_point last_sync_{};
  bool unsynced_ = false;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<RecordRow> queue_;  // guarded by mutex_
  bool stopping_ = false;         // guarded
  RecorderStatus status_;         // guarded
  std::thread writer_;
};

}  // namespace armtracker::io
