// The CSV reader (io/csv_table.hpp) and the IMU recording format (io/imu_csv.hpp): what is
// read, and that each kind of bad file gets its own error naming file, line and column.
#include <doctest/doctest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/io/csv_table.hpp"
#include "armtracker/io/imu_csv.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using armtracker::io::CsvColumns;
using armtracker::io::CsvError;
using armtracker::io::parseCsvColumns;
using armtracker::io::readCsvColumns;
using armtracker::io::readImuCsv;

// A directory of its own per test case (ctest may run cases in parallel), removed after.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::random_device entropy;
    std::ostringstream name;
    name << "armtracker_" << tag << '_' << std::hex << entropy() << entropy();
    path_ = fs::temp_directory_path() / name.str();
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  fs::path write(const std::string& file_name, const std::string& text) const {
    const fs::path file = path_ / file_name;
    std::ofstream stream(file, std::ios::binary);
    stream << text;
    REQUIRE(stream.good());
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

template <class Function>
std::optional<CsvError> csvErrorOf(Function&& function) {
  try {
    function();
  } catch (const CsvError& error) {
    return error;
  }
  return std::nullopt;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

constexpr std::array<std::string_view, 3> kTimeGyroXY = {"t", "gyr_x", "gyr_y"};

const std::string kImuHeader = "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z";
const std::string kImuRow = "0.01,0.1,0.2,0.3,1,2,9.8,20,0,-40";

}  // namespace

TEST_CASE("CSV: reads requested columns only, skipping comments and blank lines") {
  const std::string text =
      "# recorded 2026-12-13, 100 Hz\n"
      "   # an indented comment\n"
      "\n"
      "t, label ,gyr_x , gyr_y,gyr_z\n"
      "0,first sample,1.5,-2,x\n"
      "# a comment between rows\n"
      " \t \n"
      "0.01, text with spaces ,  3e-3 ,4,not a number either\n";
  const CsvColumns table = parseCsvColumns(text, "mem.csv", kTimeGyroXY);
  CHECK(table.source == "mem.csv");
  CHECK(table.header_line == 4);
  REQUIRE(table.rows() == 2);
  CHECK(table.line_numbers == std::vector<std::size_t>{5, 8});
  CHECK(table.names == std::vector<std::string>{"t", "gyr_x", "gyr_y"});
  CHECK(table.field_numbers == std::vector<std::size_t>{1, 3, 4});
  CHECK(*table.find("t") == std::vector<double>{0.0, 0.01});
  CHECK(*table.find("gyr_x") == std::vector<double>{1.5, 3e-3});
  CHECK(*table.find("gyr_y") == std::vector<double>{-2.0, 4.0});
  // gyr_z holds text but was not asked for: not parsed, not listed.
  CHECK(table.find("gyr_z") == nullptr);
  CHECK(table.find("label") == nullptr);
}

TEST_CASE("CSV: CRLF line ends, spaces and tabs around fields, a leading BOM") {
  const std::string text = "\xEF\xBB\xBF# comment\r\n t \t, gyr_x,gyr_y\r\n\r\n 1 ,\t-2.5e1 , +3\r\n4,5,6";
  const CsvColumns table = parseCsvColumns(text, "crlf.csv", kTimeGyroXY);
  REQUIRE(table.rows() == 2);
  CHECK(table.line_numbers == std::vector<std::size_t>{4, 5});
  CHECK(table.values[0] == std::vector<double>{1.0, 4.0});
  CHECK(table.values[1] == std::vector<double>{-25.0, 5.0});
  CHECK(table.values[2] == std::vector<double>{3.0, 6.0});
}

TEST_CASE("CSV: nan, NaN, inf, -inf parse as the IEEE values") {
  const CsvColumns table =
      parseCsvColumns("a,b\nnan,inf\nNaN,-inf\n-nan,Inf\n", "special.csv", {"a", "b"});
  REQUIRE(table.rows() == 3);
  for (double value : table.values[0]) CHECK(std::isnan(value));
  CHECK(table.values[1][0] == std::numeric_limits<double>::infinity());
  CHECK(table.values[1][1] == -std::numeric_limits<double>::infinity());
  CHECK(table.values[1][2] == std::numeric_limits<double>::infinity());
}

TEST_CASE("CSV: optional columns that are absent are not listed, order is as requested") {
  const CsvColumns table =
      parseCsvColumns("q_x,t,q_w\n2,1,3\n", "opt.csv", {"t"}, {"q_w", "movement", "q_x"});
  CHECK(table.names == std::vector<std::string>{"t", "q_w", "q_x"});
  CHECK(table.field_numbers == std::vector<std::size_t>{2, 3, 1});
  CHECK(table.values == std::vector<std::vector<double>>{{1.0}, {3.0}, {2.0}});
  CHECK_FALSE(table.indexOf("movement").has_value());
}

TEST_CASE("CSV: a header with no data rows gives empty columns") {
  const CsvColumns table = parseCsvColumns("# only a header\nt,gyr_x,gyr_y\n", "empty.csv", kTimeGyroXY);
  CHECK(table.rows() == 0);
  REQUIRE(table.values.size() == 3);
  CHECK(table.values[0].empty());
}

TEST_CASE("CSV: missing required column names file, header line, column and what was found") {
  const auto error = csvErrorOf([] {
    parseCsvColumns("# c\nt,gyr_y,label\n0,1,x\n", "imu.csv", kTimeGyroXY);
  });
  REQUIRE(error);
  CHECK(error->file() == "imu.csv");
  CHECK(error->line() == 2);
  CHECK(error->columnName() == "gyr_x");
  const std::string what = error->what();
  INFO(what);
  CHECK(contains(what, "imu.csv:2 (column 'gyr_x'): "));
  CHECK(contains(what, "lacks required column 'gyr_x'"));
  CHECK(contains(what, "found: t, gyr_y, label"));
  CHECK(contains(what, "expected the columns t, gyr_x, gyr_y"));
}

TEST_CASE("CSV: malformed numbers name file, line and column") {
  struct Case {
    std::string field;
    std::string problem;
  };
  const std::array<Case, 6> cases = {{{"1.2.3", "'1.2.3' is not a number"},
                                      {"abc", "'abc' is not a number"},
                                      {"  ", "empty field"},
                                      {"1e999", "'1e999' is not a number"},
                                      {"++1", "'++1' is not a number"},
                                      {"0x10", "'0x10' is not a number"}}};
  for (const Case& c : cases) {
    INFO("field: '" << c.field << "'");
    const std::string text = "t,label,gyr_x,gyr_y\n0,a,1,2\n# skipped\n1,b," + c.field + ",3\n";
    const auto error = csvErrorOf([&] { parseCsvColumns(text, "bad.csv", kTimeGyroXY); });
    REQUIRE(error);
    const std::string what = error->what();
    INFO(what);
    CHECK(error->line() == 4);
    CHECK(error->columnNumber() == 3);
    CHECK(error->columnName() == "gyr_x");
    CHECK(contains(what, "bad.csv:4:3 (column 'gyr_x'): " + c.problem + ", expected a decimal number"));
  }
}

TEST_CASE("CSV: a number too small for a double reads as it does with strtod") {
  const CsvColumns table = parseCsvColumns("a\n1e-400\n", "tiny.csv", {"a"});
  CHECK(table.values[0][0] == 0.0);
}

TEST_CASE("CSV: a malformed field in a column not requested is ignored") {
  const CsvColumns table = parseCsvColumns("t,gyr_x,gyr_y,x\n1,2,3,1.2.3\n", "ok.csv", kTimeGyroXY);
  CHECK(table.rows() == 1);
}

TEST_CASE("CSV: a short line names file, line, the first missing column and the counts") {
  const auto error = csvErrorOf([] {
    parseCsvColumns("t,gyr_x,gyr_y,label\n0,1,2,a\n1,2\n", "short.csv", kTimeGyroXY);
  });
  REQUIRE(error);
  const std::string what = error->what();
  INFO(what);
  CHECK(error->line() == 3);
  CHECK(error->columnNumber() == 3);
  CHECK(error->columnName() == "gyr_y");
  CHECK(what == "short.csv:3:3 (column 'gyr_y'): line ends after 2 fields, "
                "expected 4 fields as in the header on line 1");
}

TEST_CASE("CSV: a short line is an error even when the missing fields were not requested") {
  const auto error = csvErrorOf([] {
    parseCsvColumns("t,gyr_x,gyr_y,label\n0,1,2\n", "short.csv", kTimeGyroXY);
  });
  REQUIRE(error);
  CHECK(error->line() == 2);
  CHECK(error->columnName() == "label");
}

TEST_CASE("CSV: a long line names file, line and the field counts") {
  const auto error = csvErrorOf([] {
    parseCsvColumns("t,gyr_x,gyr_y\r\n0,1,2\r\n1,2,3,4,5\r\n", "long.csv", kTimeGyroXY);
  });
  REQUIRE(error);
  const std::string what = error->what();
  INFO(what);
  CHECK(error->line() == 3);
  CHECK(error->columnNumber() == 4);
  CHECK(error->columnName().empty());
  CHECK(what == "long.csv:3:4: line has 5 fields, expected 3 fields as in the header on line 1");
}

TEST_CASE("CSV: a requested column named twice in the header is an error") {
  const auto error = csvErrorOf([] { parseCsvColumns("t,gyr_x,gyr_y,t\n", "dup.csv", kTimeGyroXY); });
  REQUIRE(error);
  CHECK(error->line() == 1);
  CHECK(error->columnNumber() == 4);
  CHECK(contains(error->what(), "appears twice in the header (fields 1 and 4)"));
}

TEST_CASE("CSV: a file with no header line is an error") {
  const auto error = csvErrorOf([] { parseCsvColumns("# only\n\n  # comments\n", "none.csv", kTimeGyroXY); });
  REQUIRE(error);
  CHECK(error->line() == 0);
  CHECK(contains(error->what(), "none.csv: no header line"));
}

TEST_CASE("CSV: requesting a column twice is a programmer error") {
  CHECK_THROWS_AS(parseCsvColumns("t\n", "x.csv", {"t"}, {"t"}), std::invalid_argument);
}

TEST_CASE("CSV: a missing file is an error naming it") {
  TempDir dir("csv_missing");
  const fs::path file = dir.path() / "does_not_exist.csv";
  const auto error = csvErrorOf([&] { readCsvColumns(file, kTimeGyroXY); });
  REQUIRE(error);
  const std::string what = error->what();
  INFO(what);
  CHECK(error->file() == file.string());
  CHECK(error->line() == 0);
  CHECK(contains(what, file.string() + ": cannot open file (No such file or directory)"));
  // A directory is not a CSV file either.
  const auto dir_error = csvErrorOf([&] { readCsvColumns(dir.path(), kTimeGyroXY); });
  REQUIRE(dir_error);
  CHECK(contains(dir_error->what(), "is a directory"));
}

TEST_CASE("CSV: reading a file equals parsing its text, errors name the path") {
  TempDir dir("csv_file");
  const std::string text = "# c\r\nt,gyr_x,gyr_y\r\n1,2,3\r\n4,5,6\r\n";
  const fs::path file = dir.write("ok.csv", text);
  const CsvColumns from_file = readCsvColumns(file, kTimeGyroXY);
  const CsvColumns from_text = parseCsvColumns(text, file.string(), kTimeGyroXY);
  CHECK(from_file.source == file.string());
  CHECK(from_file.values == from_text.values);
  CHECK(from_file.line_numbers == from_text.line_numbers);

  const fs::path bad = dir.write("bad.csv", "t,gyr_x,gyr_y\n1,2,abc\n");
  const auto error = csvErrorOf([&] { readCsvColumns(bad, kTimeGyroXY); });
  REQUIRE(error);
  CHECK(contains(error->what(), bad.string() + ":2:3 (column 'gyr_y'): 'abc' is not a number"));
}

TEST_CASE("CSV: random corruption of a valid file parses or throws CsvError, nothing else") {
  const std::string valid = "# c\nt,gyr_x,gyr_y,label\n0,1.5,-2,a\n0.01,nan,3e-3,b\n0.02,inf,4,c\n";
  constexpr unsigned kSeed = 20261213;
  MESSAGE("seed " << kSeed);
  std::mt19937 random(kSeed);
  const std::string alphabet = "0123456789.,+-eEnaif# \t\r\nx";
  std::uniform_int_distribution<std::size_t> pick_char(0, alphabet.size() - 1);
  std::uniform_int_distribution<int> pick_edit(0, 2);
  int parsed = 0;
  int rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = valid;
    const int edits = 1 + trial % 4;
    for (int e = 0; e < edits; ++e) {
      std::uniform_int_distribution<std::size_t> pick_pos(0, text.size() - 1);
      const std::size_t pos = pick_pos(random);
      switch (pick_edit(random)) {
        case 0: text[pos] = alphabet[pick_char(random)]; break;
        case 1: text.insert(pos, 1, alphabet[pick_char(random)]); break;
        default: text.erase(pos, 1); break;
      }
    }
    try {
      const CsvColumns table = parseCsvColumns(text, "fuzz.csv", kTimeGyroXY);
      for (const std::vector<double>& column : table.values) REQUIRE(column.size() == table.rows());
      ++parsed;
    } catch (const CsvError& error) {
      // Every error places itself in the file.
      CHECK(std::string(error.what()).rfind("fuzz.csv", 0) == 0);
      ++rejected;
    }
  }
  // Both outcomes happen, or the corruption was not exercising the parser.
  CHECK(parsed > 100);
  CHECK(rejected > 100);
}

TEST_CASE("IMU CSV: readImuCsv reads samples, truth (q_* or true_q_*) and movement") {
  TempDir dir("imu_csv");
  for (const std::string prefix : {"q_", "true_q_"}) {
    INFO("truth columns " << prefix << "*");
    const std::string text = "# rate 100 Hz\n" + kImuHeader + ",movement," + prefix + "w," + prefix +
                             "x," + prefix + "y," + prefix + "z\n" +
                             "0,0.1,0.2,0.3,1,2,9.8,20,0,-40,0,1,0,0,0\n" +
                             "0.01,nan,0,0,0,0,0,0,0,0,1,nan,nan,nan,nan\n" +
                             "0.02,0,0,0,0,0,0,0,0,0,1,0.7071068,0,0,0.7071068\n";
    const fs::path file = dir.write(prefix + "imu.csv", text);
    const armtracker::io::ImuRecording recording = readImuCsv(file);
    REQUIRE(recording.samples.size() == 3);
    const armtracker::ImuSample& first = recording.samples[0];
    CHECK(first.t_s == 0.0);
    CHECK(first.gyro_sensor_rad_s == Eigen::Vector3d(0.1, 0.2, 0.3));
    CHECK(first.accel_sensor_mps2 == Eigen::Vector3d(1, 2, 9.8));
    CHECK(first.mag_sensor_ut == Eigen::Vector3d(20, 0, -40));
    CHECK(recording.samples[2].t_s == 0.02);
    // Sensor NaN is kept for checkSample() to reject.
    CHECK(std::isnan(recording.samples[1].gyro_sensor_rad_s.x()));
    CHECK(recording.movement == std::vector<unsigned char>{0, 1, 1});
    REQUIRE(recording.truth_q_world_from_sensor.size() == 3);
    CHECK(armtracker::test::angleDeg(recording.truth_q_world_from_sensor[0],
                                     Eigen::Quaterniond::Identity()) == doctest::Approx(0.0));
    CHECK(recording.truth_q_world_from_sensor[1].coeffs().array().isNaN().all());
    // (w, x, y, z) order: 90° about z, not about x (a coeffs() mix-up would give that).
    const Eigen::Quaterniond about_z(Eigen::AngleAxisd(armtracker::kPi / 2, Eigen::Vector3d::UnitZ()));
    CHECK(armtracker::test::angleDeg(recording.truth_q_world_from_sensor[2], about_z) < 1e-5);
    CHECK(recording.truth_q_world_from_sensor[2].norm() == doctest::Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("IMU CSV: without truth or movement columns those vectors are empty") {
  TempDir dir("imu_csv_bare");
  const fs::path file = dir.write("bare.csv", kImuHeader + "\n" + kImuRow + "\n" + kImuRow + "\n");
  const armtracker::io::ImuRecording recording = readImuCsv(file);
  CHECK(recording.samples.size() == 2);
  CHECK(recording.truth_q_world_from_sensor.empty());
  CHECK(recording.movement.empty());
}

TEST_CASE("IMU CSV: a movement value other than 0 or 1 names file, line and column") {
  TempDir dir("imu_csv_movement");
  for (const std::string value : {"2", "0.5", "nan", "-1"}) {
    INFO("movement " << value);
    const fs::path file = dir.write(
        "movement.csv", kImuHeader + ",movement\n" + kImuRow + ",0\n# gap\n" + kImuRow + "," + value + "\n");
    const auto error = csvErrorOf([&] { readImuCsv(file); });
    REQUIRE(error);
    const std::string what = error->what();
    INFO(what);
    CHECK(error->line() == 4);
    CHECK(error->columnNumber() == 11);
    CHECK(error->columnName() == "movement");
    CHECK(contains(what, file.string() + ":4:11 (column 'movement'): movement flag "));
    CHECK(contains(what, " is not 0 or 1, expected 0 or 1"));
  }
}

TEST_CASE("IMU CSV: a required IMU column missing names it") {
  TempDir dir("imu_csv_missing");
  const fs::path file = dir.write("no_mag_z.csv", "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y\n");
  const auto error = csvErrorOf([&] { readImuCsv(file); });
  REQUIRE(error);
  CHECK(error->columnName() == "mag_z");
  CHECK(error->line() == 1);
}

TEST_CASE("IMU CSV: truth columns partial, doubled, infinite or not unit are errors") {
  TempDir dir("imu_csv_truth");
  const auto errorFor = [&](const std::string& extra_header, const std::string& extra_row) {
    const fs::path file = dir.write("truth.csv", kImuHeader + extra_header + "\n" + kImuRow + extra_row + "\n");
    return csvErrorOf([&] { readImuCsv(file); });
  };
  const auto partial = errorFor(",q_w,q_x,q_y", ",1,0,0");
  REQUIRE(partial);
  CHECK(partial->columnName() == "q_z");
  CHECK(contains(partial->what(), "only part of the truth quaternion"));

  const auto doubled = errorFor(",q_w,q_x,q_y,q_z,true_q_w,true_q_x,true_q_y,true_q_z", ",1,0,0,0,1,0,0,0");
  REQUIRE(doubled);
  CHECK(contains(doubled->what(), "both q_* and true_q_*"));

  const auto infinite = errorFor(",q_w,q_x,q_y,q_z", ",1,inf,0,0");
  REQUIRE(infinite);
  CHECK(infinite->line() == 2);
  CHECK(infinite->columnName() == "q_x");

  const auto not_unit = errorFor(",q_w,q_x,q_y,q_z", ",2,0,0,0");
  REQUIRE(not_unit);
  CHECK(contains(not_unit->what(), "norm 2, expected a unit quaternion"));
}

TEST_CASE("CSV: writeQuaternionCsv round trip through readCsvColumns") {
  TempDir dir("csv_roundtrip");
  constexpr unsigned kSeed = 7;
  MESSAGE("seed " << kSeed);
  std::mt19937 random(kSeed);
  std::normal_distribution<double> normal;
  std::vector<double> t_s;
  std::vector<Eigen::Quaterniond> quaternions;
  for (int i = 0; i < 200; ++i) {
    t_s.push_back(0.0035 * i + 1e-3 * normal(random));
    quaternions.push_back(Eigen::Quaterniond(normal(random), normal(random), normal(random), normal(random)).normalized());
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  quaternions[5] = Eigen::Quaterniond(nan, nan, nan, nan);
  quaternions[6] = Eigen::Quaterniond(-nan, -nan, -nan, -nan);
  quaternions[7] = Eigen::Quaterniond(0.0, -1.0, 0.0, 1e-300);

  const fs::path file = dir.path() / "out.csv";
  armtracker::io::writeQuaternionCsv(file, t_s, quaternions);
  const CsvColumns table = readCsvColumns(file, {"t", "q_w", "q_x", "q_y", "q_z"});
  CHECK(table.header_line == 1);
  REQUIRE(table.rows() == t_s.size());
  // t is written with the shortest exact text: it reads back bit for bit.
  CHECK(table.values[0] == t_s);
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    const Eigen::Quaterniond& q = quaternions[i];
    const Eigen::Quaterniond read(table.values[1][i], table.values[2][i], table.values[3][i], table.values[4][i]);
    if (q.coeffs().hasNaN()) {
      CHECK(read.coeffs().array().isNaN().all());
      continue;
    }
    // 9 significant digits: each component within 5e-9 relative.
    for (int k = 0; k < 4; ++k) {
      CHECK(std::abs(read.coeffs()[k] - q.coeffs()[k]) <= 5e-9 * std::abs(q.coeffs()[k]));
    }
  }
  // "nan", never "-nan", for an unknown orientation.
  std::ifstream stream(file);
  std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  CHECK(text.rfind("t,q_w,q_x,q_y,q_z\n", 0) == 0);
  CHECK_FALSE(contains(text, "-nan"));
  CHECK(contains(text, ",nan,nan,nan,nan\n"));
}

TEST_CASE("CSV: writeQuaternionCsv to an unwritable path names the file") {
  TempDir dir("csv_unwritable");
  const fs::path file = dir.path() / "no_such_dir" / "out.csv";
  const std::vector<double> t_s = {0.0};
  const std::vector<Eigen::Quaterniond> quaternions = {Eigen::Quaterniond::Identity()};
  try {
    armtracker::io::writeQuaternionCsv(file, t_s, quaternions);
    FAIL("no error for " << file);
  } catch (const std::runtime_error& error) {
    INFO(error.what());
    CHECK(contains(error.what(), file.string()));
  }
  // A full disk shows only when the buffer is flushed: the error must still come.
  if (fs::exists("/dev/full")) {
    const std::vector<double> many_t_s(10000, 1.0);
    const std::vector<Eigen::Quaterniond> many(10000, Eigen::Quaterniond::Identity());
    CHECK_THROWS_WITH_AS(armtracker::io::writeQuaternionCsv("/dev/full", many_t_s, many),
                         doctest::Contains("/dev/full"), std::runtime_error);
  }
  CHECK_THROWS_AS(armtracker::io::writeQuaternionCsv(dir.path() / "x.csv", t_s, {}), std::invalid_argument);
}

TEST_CASE("CSV: a BROAD recording reads completely") {
  const fs::path broad = armtracker::test::broadDir();
  if (broad.empty()) {
    MESSAGE("shared/data/broad absent: skipped");
    return;
  }
  const fs::path file = broad / "01_undisturbed_slow_rotation_A.csv";
  std::ifstream stream(file, std::ios::binary);
  std::size_t lines = 0;
  for (std::string line; std::getline(stream, line);) ++lines;
  const auto start = std::chrono::steady_clock::now();
  const armtracker::io::ImuRecording recording = readImuCsv(file);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  MESSAGE("read " << file.filename() << " at " << static_cast<double>(fs::file_size(file)) / 1e6 / elapsed_s << " MB/s");
  // One comment line and the header, then one sample per line.
  REQUIRE(recording.samples.size() == lines - 2);
  CHECK(recording.truth_q_world_from_sensor.size() == lines - 2);
  CHECK(recording.movement.size() == lines - 2);
  // The first row, as in the file.
  CHECK(recording.samples[0].gyro_sensor_rad_s.x() == -0.001064651);
  CHECK(recording.samples[0].mag_sensor_ut.z() == -38.33789);
  CHECK(recording.samples[1].t_s == 0.0035);
  CHECK(recording.truth_q_world_from_sensor[0].w() == doctest::Approx(0.9997327).epsilon(1e-6));
}
