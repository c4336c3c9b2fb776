// The recording format: a round trip keeps every column, and malformed files are refused
// with the file, line and column named.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/csv_table.hpp"
#include "armtracker/math/so3.hpp"

using namespace armtracker;

namespace {

std::filesystem::path tempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("armtracker-rec-" + std::to_string(::getpid()) + "-" + name);
}

ArmRecording sampleRecording() {
  ArmRecording r;
  for (int i = 0; i < 5; ++i) {
    ImuSample s;
    s.t_s = 0.01 * i;
    s.gyro_sensor_rad_s = {0.1 * i, -0.2, 0.3};
    s.accel_sensor_mps2 = {0.01, 0.02, 9.81};
    s.mag_sensor_ut = {1.0, 20.0, -40.0 + i};
    r.samples.push_back(s);
    r.pot_raw.push_back(300 + i);
    ArmTruth t;
    t.q_G_from_upperarm = so3::exp(Eigen::Vector3d(0.1 * i, 0.2, -0.3));
    t.elbow_rad = 0.05 * i;
    t.elbow_G_m = {0.3, 0.01 * i, 0.0};
    t.wrist_G_m = {0.55, 0.02 * i, -0.01};
    r.truth.push_back(t);
  }
  return r;
}

}  // namespace

TEST_CASE("recording: a round trip keeps samples, potentiometer counts and truth exactly") {
  const auto file = tempFile("roundtrip.csv");
  const ArmRecording written = sampleRecording();
  io::writeArmRecording(file, written);
  const ArmRecording read = io::readArmRecording(file);
  std::filesystem::remove(file);
  REQUIRE(read.samples.size() == written.samples.size());
  REQUIRE(read.pot_raw == written.pot_raw);
  REQUIRE(read.truth.size() == written.truth.size());
  CHECK(read.elbow_rad.empty());
  for (std::size_t i = 0; i < written.samples.size(); ++i) {
    // Shortest round-trip text: exact for every double.
    CHECK(read.samples[i].t_s == written.samples[i].t_s);
    CHECK(read.samples[i].gyro_sensor_rad_s == written.samples[i].gyro_sensor_rad_s);
    CHECK(read.samples[i].mag_sensor_ut == written.samples[i].mag_sensor_ut);
    CHECK(so3::angleBetween(read.truth[i].q_G_from_upperarm, written.truth[i].q_G_from_upperarm) < 1e-12);
    CHECK(read.truth[i].elbow_rad == doctest::Approx(written.truth[i].elbow_rad).epsilon(1e-14));
    CHECK(read.truth[i].wrist_G_m == written.truth[i].wrist_G_m);
  }
}

TEST_CASE("recording: bad potentiometer counts and partial truth are refused with their place") {
  const char* header = "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,pot_raw\n";
  const auto file = tempFile("bad_pot.csv");
  std::ofstream(file) << header << "0,0,0,0,0,0,9.8,0,20,-40,300\n0.01,0,0,0,0,0,9.8,0,20,-40,12.5\n";
  CHECK_THROWS_WITH_AS(io::readArmRecording(file), doctest::Contains(":3:11 (column 'pot_raw')"), io::CsvError);
  std::ofstream(file) << "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,true_elbow_x\n0,0,0,0,0,0,9.8,0,20,-40,0.3\n";
  CHECK_THROWS_WITH_AS(io::readArmRecording(file), doctest::Contains("incomplete set of truth columns"), io::CsvError);
  std::filesystem::remove(file);
}

TEST_CASE("recording: an unwritable path is an error naming it") {
  CHECK_THROWS_WITH(io::writeArmRecording("/nonexistent-dir/x.csv", sampleRecording()),
                    doctest::Contains("/nonexistent-dir/x.csv"));
}

TEST_CASE("recording: text in memory parses as the file does, and its errors carry the given name") {
  const auto file = tempFile("memory.csv");
  io::writeArmRecording(file, sampleRecording());
  const std::string text = io::readCsvText(file);
  const ArmRecording from_file = io::readArmRecording(file);
  std::filesystem::remove(file);
  const ArmRecording from_text = io::parseArmRecording(text, "upload.csv");
  REQUIRE(from_text.samples.size() == from_file.samples.size());
  CHECK(from_text.pot_raw == from_file.pot_raw);
  for (std::size_t i = 0; i < from_file.samples.size(); ++i) {
    CHECK(from_text.samples[i].accel_sensor_mps2 == from_file.samples[i].accel_sensor_mps2);
    CHECK(from_text.truth[i].elbow_G_m == from_file.truth[i].elbow_G_m);
  }
  const std::string partial_truth = "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,true_elbow_x\n0,0,0,0,0,0,9.8,0,20,-40,0.3\n";
  CHECK_THROWS_WITH_AS(io::parseArmRecording(partial_truth, "upload.csv"), doctest::Contains("upload.csv:1"), io::CsvError);
  CHECK_THROWS_WITH_AS(io::parseImuCsv("t,gyr_x\n0,1\n", "upload.csv"), doctest::Contains("upload.csv"), io::CsvError);
  CHECK_THROWS_WITH_AS(io::readCsvText(std::filesystem::temp_directory_path()), doctest::Contains("is a directory"), io::CsvError);
}
