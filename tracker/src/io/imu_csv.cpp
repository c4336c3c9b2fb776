#include "armtracker/io/imu_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "armtracker/io/csv_table.hpp"
#include "armtracker/io/text_file.hpp"

namespace armtracker::io {

namespace {

constexpr std::array<std::string_view, 10> kRequired = {
    "t", "gyr_x", "gyr_y", "gyr_z", "acc_x", "acc_y", "acc_z", "mag_x", "mag_y", "mag_z"};
constexpr std::array<std::string_view, 4> kTruth = {"q_w", "q_x", "q_y", "q_z"};
constexpr std::array<std::string_view, 4> kTrueTruth = {"true_q_w", "true_q_x", "true_q_y",
                                                       "true_q_z"};
constexpr std::string_view kMovement = "movement";

// A truth quaternion is unit up to the file's rounding; farther off, the columns are not
// what their names say.
constexpr double kTruthNormTolerance = 0.01;

// The column indices of one truth set, or empty if none of it is present; a partial set is
// an error at the header.
std::optional<std::array<std::size_t, 4>> truthColumns(const CsvColumns& table,
                                                       const std::array<std::string_view, 4>& set) {
  std::array<std::optional<std::size_t>, 4> found;
  std::size_t present = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    found[i] = table.indexOf(set[i]);
    if (found[i]) ++present;
  }
  if (present == 0) return std::nullopt;
  if (present < 4) {
    for (std::size_t i = 0; i < 4; ++i) {
      if (found[i]) continue;
      throw CsvError(table.source, table.header_line, 0, std::string(set[i]),
                     "header has only part of the truth quaternion",
                     "all of " + std::string(set[0]) + ", " + std::string(set[1]) + ", " +
                         std::string(set[2]) + ", " + std::string(set[3]) + " or none");
    }
  }
  return std::array<std::size_t, 4>{*found[0], *found[1], *found[2], *found[3]};
}

Eigen::Vector3d vectorAt(const CsvColumns& table, std::size_t first_column, std::size_t row) {
  return {table.values[first_column][row], table.values[first_column + 1][row],
          table.values[first_column + 2][row]};
}

}  // namespace

ImuRecording readImuCsv(const std::filesystem::path& file) { return parseImuCsv(readCsvText(file), file.string()); }

ImuRecording parseImuCsv(std::string_view csv_text, std::string_view display_name) {
  std::array<std::string_view, 9> optional{};
  std::size_t n = 0;
  for (std::string_view name : kTruth) optional[n++] = name;
  for (std::string_view name : kTrueTruth) optional[n++] = name;
  optional[n++] = kMovement;
  const CsvColumns table = parseCsvColumns(csv_text, display_name, kRequired, optional);

  // readCsvColumns lists the required columns first, in the order asked.
  constexpr std::size_t kT = 0;
  constexpr std::size_t kGyro = 1;
  constexpr std::size_t kAccel = 4;
  constexpr std::size_t kMag = 7;
  const std::size_t rows = table.rows();

  ImuRecording recording;
  recording.samples.resize(rows);
  for (std::size_t row = 0; row < rows; ++row) {
    ImuSample& sample = recording.samples[row];
    sample.t_s = table.values[kT][row];
    sample.gyro_sensor_rad_s = vectorAt(table, kGyro, row);
    sample.accel_sensor_mps2 = vectorAt(table, kAccel, row);
    sample.mag_sensor_ut = vectorAt(table, kMag, row);
  }

  const std::optional<std::array<std::size_t, 4>> truth = truthColumns(table, kTruth);
  const std::optional<std::array<std::size_t, 4>> true_truth = truthColumns(table, kTrueTruth);
  if (truth && true_truth) {
    throw CsvError(table.source, table.header_line, table.field_numbers[(*true_truth)[0]],
                   std::string(kTrueTruth[0]), "header has both q_* and true_q_* columns",
                   "one truth quaternion");
  }
  if (truth || true_truth) {
    const std::array<std::size_t, 4>& wxyz = truth ? *truth : *true_truth;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    recording.truth_q_world_from_sensor.reserve(rows);
    for (std::size_t row = 0; row < rows; ++row) {
      const Eigen::Quaterniond q(table.values[wxyz[0]][row], table.values[wxyz[1]][row],
                                 table.values[wxyz[2]][row], table.values[wxyz[3]][row]);
      if (q.coeffs().hasNaN()) {
        recording.truth_q_world_from_sensor.emplace_back(nan, nan, nan, nan);
        continue;
      }
      for (std::size_t i = 0; i < 4; ++i) {
        if (!std::isfinite(table.values[wxyz[i]][row])) {
          throw table.cellError(wxyz[i], row, "infinite truth quaternion component",
                                "a finite number, or nan where the reference is unknown");
        }
      }
      const double norm = q.norm();
      if (!(std::abs(norm - 1.0) <= kTruthNormTolerance)) {
        char text[32];
        const std::to_chars_result written =
            std::to_chars(text, text + sizeof text, norm, std::chars_format::general, 6);
        throw table.cellError(wxyz[0], row,
                              "truth quaternion has norm " + std::string(text, written.ptr),
                              "a unit quaternion (w, x, y, z)");
      }
      recording.truth_q_world_from_sensor.push_back(q.normalized());
    }
  }

  if (const std::optional<std::size_t> column = table.indexOf(kMovement)) {
    const std::vector<double>& values = table.values[*column];
    recording.movement.reserve(rows);
    for (std::size_t row = 0; row < rows; ++row) {
      const double value = values[row];
      if (value != 0.0 && value != 1.0) {
        char text[32];
        const std::to_chars_result written = std::to_chars(text, text + sizeof text, value);
        throw table.cellError(*column, row,
                              "movement flag " + std::string(text, written.ptr) + " is not 0 or 1",
                              "0 or 1");
      }
      recording.movement.push_back(value == 1.0 ? 1 : 0);
    }
  }
  return recording;
}

void writeQuaternionCsv(const std::filesystem::path& file, std::span<const double> t_s,
                        std::span<const Eigen::Quaterniond> q_world_from_sensor) {
  if (t_s.size() != q_world_from_sensor.size()) {
    throw std::invalid_argument("writeQuaternionCsv: " + std::to_string(t_s.size()) +
                                " time stamps but " + std::to_string(q_world_from_sensor.size()) +
                                " quaternions");
  }
  // Formatted into memory first: one write, and no locale can change the decimal point.
  std::string text = "t,q_w,q_x,q_y,q_z\n";
  text.reserve(text.size() + t_s.size() * 72);
  constexpr int kDigits = 9;  // %.9g, ~1e-9 rad
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    const Eigen::Quaterniond& q = q_world_from_sensor[i];
    appendCsvNumber(text, t_s[i]);
    for (const double component : {q.w(), q.x(), q.y(), q.z()}) appendCsvNumber(text += ',', component, kDigits);
    text += '\n';
  }

  writeTextFile(file, text);
}

}  // namespace armtracker::io
