// The crash-safe recorder: exact read-back with the project's reader, whole lines only,
// kill -9 mid-recording, an unwritable path, a full disk (/dev/full, and a tiny tmpfs
// where this process may mount one).
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/csv_table.hpp"
#include "armtracker/io/recorder.hpp"
#include "armtracker/io/text_file.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"

using namespace armtracker;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(ARMTRACKER_BINARY_DIR) / "stream_test_files";
  fs::create_directories(dir);
  return dir / name;
}

// A simulated stream (reach_forward, seed 3): readings, pot counts, and the truth standing in
// for the estimate; status and link counters vary so that each column is checked.
std::vector<io::RecordRow> simulatedRows(double seconds) {
  sim::MotionSpec spec;
  spec.duration_s = seconds;
  spec.seed = 3;
  const auto samples = sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{}, ArmGeometry{}, seconds, 3);
  std::vector<io::RecordRow> rows;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const sim::SimSample& s = samples[i];
    io::RecordRow r;
    r.t_s = s.t_s;
    r.gyro_sensor_rad_s = s.imu.gyro_sensor_rad_s;
    r.accel_sensor_mps2 = s.imu.accel_sensor_mps2;
    r.mag_sensor_ut = s.imu.mag_sensor_ut;
    r.pot_counts = s.pot_raw;
    r.est_q_G_from_upperarm = s.truth.q_G_from_upperarm;
    r.est_elbow_rad = s.truth.elbow_rad;
    r.est_elbow_G_m = s.truth.elbow_G_m;
    r.est_wrist_G_m = s.truth.wrist_G_m;
    r.status = i < 250 ? 1 : 2;
    r.link_lost_frames = i / 7;
    r.link_crc_failures = i / 13;
    rows.push_back(r);
  }
  return rows;
}

// Every row in the file equals the source row of the same index (the format is exact).
void checkRowsMatch(const fs::path& file, const std::vector<io::RecordRow>& rows, std::size_t expected_rows) {
  const ArmRecording rec = io::readArmRecording(file);
  REQUIRE(rec.samples.size() == expected_rows);
  REQUIRE(rec.pot_raw.size() == expected_rows);
  const io::CsvColumns est = io::readCsvColumns(file, {"est_q_w", "est_q_y", "est_elbow_deg", "est_wrist_z", "status",
                                                       "link_lost_frames", "link_crc_failures"});
  for (std::size_t i = 0; i < expected_rows; ++i) {
    const io::RecordRow& r = rows[i];
    CAPTURE(i);
    REQUIRE(rec.samples[i].t_s == r.t_s);
    REQUIRE(rec.samples[i].gyro_sensor_rad_s == r.gyro_sensor_rad_s);
    REQUIRE(rec.samples[i].accel_sensor_mps2 == r.accel_sensor_mps2);
    REQUIRE(rec.samples[i].mag_sensor_ut == r.mag_sensor_ut);
    REQUIRE(rec.pot_raw[i] == static_cast<int>(*r.pot_counts));
    REQUIRE(est.values[0][i] == r.est_q_G_from_upperarm.w());
    REQUIRE(est.values[1][i] == r.est_q_G_from_upperarm.y());
    // deg = rad·(180/π) is one rounding away from what the file holds.
    REQUIRE(est.values[2][i] == doctest::Approx(r.est_elbow_rad * 57.29577951308232).epsilon(1e-15));
    REQUIRE(est.values[3][i] == r.est_wrist_G_m.z());
    REQUIRE(est.values[4][i] == r.status);
    REQUIRE(est.values[5][i] == static_cast<double>(r.link_lost_frames));
    REQUIRE(est.values[6][i] == static_cast<double>(r.link_crc_failures));
  }
}

}  // namespace

TEST_CASE("recorder: the file reads back exactly with the project's reader, no line crosses a page") {
  const fs::path file = scratch("recorder_roundtrip.csv");
  const auto rows = simulatedRows(8.0);
  {
    io::Recorder recorder({.file = file});
    for (const auto& r : rows) recorder.append(r);
    recorder.close();
    const io::RecorderStatus st = recorder.status();
    CHECK_FALSE(st.failed);
    CHECK(st.rows_written == rows.size());
    CHECK(st.rows_dropped == 0);
    CHECK(st.syncs >= 1);
    CHECK(st.bytes_written == fs::file_size(file));
  }
  checkRowsMatch(file, rows, rows.size());
  // The page rule: every full page of the file ends a line.
  const std::string text = io::readTextFile(file);
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  REQUIRE(text.size() > 20 * page);
  for (std::size_t end = page; end <= text.size(); end += page) {
    CAPTURE(end);
    CHECK(text[end - 1] == '\n');
  }
}

TEST_CASE("recorder: a row without the pot value the header has is rejected and counted") {
  const fs::path file = scratch("recorder_reject.csv");
  auto rows = simulatedRows(1.0);
  rows[5].pot_counts.reset();
  rows[6].pot_counts = 70000.0;  // beyond 16-bit counts
  io::Recorder recorder({.file = file});
  for (const auto& r : rows) recorder.append(r);
  recorder.close();
  CHECK(recorder.status().rows_rejected == 2);
  CHECK(io::readArmRecording(file).samples.size() == rows.size() - 2);
}

TEST_CASE("recorder: kill -9 mid-recording leaves a readable file missing at most 1 s") {
  const fs::path file = scratch("recorder_kill9.csv");
  const auto rows = simulatedRows(6.0);
  int progress[2];
  REQUIRE(::pipe(progress) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // The child records the stream at its real pace (100 Hz) and reports each append.
    ::close(progress[0]);
    io::Recorder recorder({.file = file});
    for (std::uint32_t i = 0; i < rows.size(); ++i) {
      recorder.append(rows[i]);
      if (::write(progress[1], &i, sizeof i) != sizeof i) ::_exit(3);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::_exit(0);
  }
  ::close(progress[1]);
  // Kill once 250 rows (2.5 s) have been appended: mid-stream, some writes in flight.
  std::uint32_t last = 0;
  while (::read(progress[0], &last, sizeof last) == sizeof last && last < 250) {
  }
  REQUIRE(::kill(child, SIGKILL) == 0);
  int wstatus = 0;
  ::waitpid(child, &wstatus, 0);
  CHECK(WIFSIGNALED(wstatus));
  for (std::uint32_t i = 0; ::read(progress[0], &i, sizeof i) == sizeof i;) last = i;  // appends before the kill
  ::close(progress[0]);

  const ArmRecording rec = io::readArmRecording(file);  // throws on a torn line
  const std::size_t appended = last + 1;
  const std::size_t lost = appended - rec.samples.size();
  MESSAGE("kill -9 after " << appended << " appended rows: " << rec.samples.size() << " in the file, " << lost
                           << " lost (" << lost * 10 << " ms at 100 Hz)");
  REQUIRE(rec.samples.size() <= appended);
  CHECK(lost <= 100);  // the promise: at most 1 s of samples
  checkRowsMatch(file, rows, rec.samples.size());
}

TEST_CASE("recorder: kill -9 while writing flat out never leaves a torn line") {
  // No pacing: the writer thread is inside write(2) much of the time, so kills land mid-write.
  const auto rows = simulatedRows(30.0);
  std::mt19937 rng(21);  // fixed seed for the kill delays
  std::uniform_int_distribution<int> delay_ms(20, 200);
  for (int trial = 0; trial < 5; ++trial) {
    const fs::path file = scratch("recorder_kill9_flat_" + std::to_string(trial) + ".csv");
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      io::Recorder recorder({.file = file, .write_interval_s = 0.001, .queue_capacity = 10'000'000});
      for (;;) {
        for (const auto& r : rows) recorder.append(r);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    // The kill must land while rows stream, not before the child has started: wait (up to
    // 10 s on a loaded machine) until the header and some rows have reached the file.
    // (file_size reports an error, not 0, for a file the child has not created yet: as 0.)
    const auto started = std::chrono::steady_clock::now();
    const auto size_now = [&file] {
      std::error_code size_error;
      const std::uintmax_t size = fs::file_size(file, size_error);
      return size_error ? std::uintmax_t{0} : size;
    };
    while (size_now() < 8192 && std::chrono::steady_clock::now() - started < std::chrono::seconds(10)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const int wait_ms = delay_ms(rng);
    std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
    REQUIRE(::kill(child, SIGKILL) == 0);
    ::waitpid(child, nullptr, 0);
    CAPTURE(trial);
    CAPTURE(wait_ms);
    const ArmRecording rec = io::readArmRecording(file);  // throws on a torn line
    CHECK(fs::file_size(file) > 0);
    // Rows repeat the stream; each one must equal its source row.
    for (std::size_t i = 0; i < rec.samples.size(); ++i) {
      REQUIRE(rec.samples[i].t_s == rows[i % rows.size()].t_s);
      REQUIRE(rec.samples[i].mag_sensor_ut == rows[i % rows.size()].mag_sensor_ut);
    }
    MESSAGE("trial " << trial << ": killed after " << wait_ms << " ms, " << rec.samples.size() << " whole rows");
    fs::remove(file);  // up to ~15 MB each
  }
}

TEST_CASE("recorder: an unwritable path is reported once in the status, append keeps working") {
  io::Recorder recorder({.file = "/nonexistent-dir-armtracker/rec.csv"});
  const auto rows = simulatedRows(0.2);
  for (const auto& r : rows) recorder.append(r);  // must not throw or block
  const io::RecorderStatus st = recorder.status();
  CHECK(st.failed);
  CHECK(st.error == "cannot open for writing '/nonexistent-dir-armtracker/rec.csv': No such file or directory");
  CHECK(st.rows_dropped == rows.size());
  CHECK(st.rows_written == 0);
}

TEST_CASE("recorder: a full disk (/dev/full: ENOSPC) is reported, later rows are dropped") {
  if (!fs::exists("/dev/full")) {
    MESSAGE("skipped: no /dev/full");
    return;
  }
  io::Recorder recorder({.file = "/dev/full", .write_interval_s = 0.01});
  const auto rows = simulatedRows(0.5);
  for (const auto& r : rows) recorder.append(r);
  recorder.close();
  const io::RecorderStatus st = recorder.status();
  CHECK(st.failed);
  CHECK(st.error == "cannot write '/dev/full': No space left on device");
  CHECK(st.rows_written == 0);
  CHECK(st.rows_dropped == rows.size());
}

TEST_CASE("recorder: a tmpfs filling up mid-recording leaves whole rows that read back") {
  const fs::path dir = scratch("tiny_tmpfs");
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
    MESSAGE("skipped: cannot mount a 64 KiB tmpfs here (needs root and mount permission)");
    return;
  }
  const fs::path file = dir / "rec.csv";
  const auto rows = simulatedRows(6.0);  // ~250 KB: more than fits
  io::RecorderStatus st;
  {
    io::Recorder recorder({.file = file});
    for (const auto& r : rows) recorder.append(r);
    recorder.close();
    st = recorder.status();
  }
  CHECK(st.failed);
  CHECK(st.error.find("No space left on device") != std::string::npos);
  CHECK(st.rows_written > 0);
  CHECK(st.rows_written + st.rows_dropped == rows.size());
  checkRowsMatch(file, rows, st.rows_written);
  ::umount2(dir.c_str(), MNT_DETACH);
}
