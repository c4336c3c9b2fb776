#include "armtracker/io/arm_recording.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "armtracker/conventions.hpp"
#include "armtracker/io/csv_table.hpp"
#include "armtracker/io/text_file.hpp"

namespace armtracker::io {

namespace {

constexpr std::string_view kTruthPositionColumns[] = {"true_elbow_deg", "true_elbow_x", "true_elbow_y", "true_elbow_z",
                                                      "true_wrist_x",   "true_wrist_y", "true_wrist_z"};

constexpr std::string_view kYawResetWord = "yaw_reset";
constexpr std::string_view kYawResetTime = "t_s=";

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && isBlank(text.front())) text.remove_prefix(1);
  while (!text.empty() && isBlank(text.back())) text.remove_suffix(1);
  return text;
}

// The "# yaw_reset t_s=T" lines (arm_recording.hpp), in file order.
std::vector<double> parseYawResets(std::string_view text, std::string_view display_name) {
  std::vector<double> times;
  std::size_t line_number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = trimmed(text.substr(0, end));
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++line_number;
    if (line.empty() || line.front() != '#') continue;
    line = trimmed(line.substr(1));
    if (line.substr(0, kYawResetWord.size()) != kYawResetWord) continue;
    std::string_view rest = line.substr(kYawResetWord.size());
    if (!rest.empty() && !isBlank(rest.front())) continue;  // another word that starts alike
    rest = trimmed(rest);
    double t_s = 0.0;
    const char* first = rest.data() + std::min(rest.size(), kYawResetTime.size());
    const auto [at, error] = std::from_chars(first, rest.data() + rest.size(), t_s);
    if (rest.substr(0, kYawResetTime.size()) != kYawResetTime || error != std::errc() ||
        at != rest.data() + rest.size() || !std::isfinite(t_s)) {
      throw CsvError(std::string(display_name), line_number, 0, "",
                     "a yaw_reset comment without a usable time: '" + std::string(line) + "'",
                     "'# yaw_reset t_s=SECONDS' with a finite number of seconds");
    }
    times.push_back(t_s);
  }
  return times;
}

}  // namespace

std::string yawResetLine(double t_s) {
  std::string line = "# ";
  line += kYawResetWord;
  line += ' ';
  line += kYawResetTime;
  appendCsvNumber(line, t_s);
  line += '\n';
  return line;
}

void writeArmRecording(const std::filesystem::path& file, const ArmRecording& r) {
  const std::size_t n = r.samples.size();
  const auto check = [&](std::size_t size, const char* what) {
    if (size != 0 && size != n) throw std::invalid_argument(std::string("writeArmRecording: ") + what + " length differs");
  };
  check(r.pot_raw.size(), "pot_raw");
  check(r.elbow_rad.size(), "elbow_rad");
  check(r.truth.size(), "truth");
  std::string text = "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z";
  if (!r.pot_raw.empty()) text += ",pot_raw";
  if (!r.elbow_rad.empty()) text += ",elbow_deg";
  if (!r.truth.empty()) {
    text += ",true_q_w,true_q_x,true_q_y,true_q_z";
    for (const auto name : kTruthPositionColumns) (text += ',') += name;
  }
  text += '\n';
  text.reserve(n * 220);
  // Each reset's line goes before the row it applies at; those after the last sample at the end.
  std::vector<double> resets = r.yaw_reset_t_s;
  std::sort(resets.begin(), resets.end());
  auto next_reset = resets.begin();
  for (std::size_t i = 0; i < n; ++i) {
    const ImuSample& s = r.samples[i];
    for (; next_reset != resets.end() && *next_reset <= s.t_s; ++next_reset) text += yawResetLine(*next_reset);
    appendCsvNumber(text, s.t_s);
    for (const Eigen::Vector3d* v : {&s.gyro_sensor_rad_s, &s.accel_sensor_mps2, &s.mag_sensor_ut}) {
      for (int k = 0; k < 3; ++k) appendCsvNumber(text += ',', (*v)(k));
    }
    if (!r.pot_raw.empty()) (text += ',') += std::to_string(r.pot_raw[i]);
    if (!r.elbow_rad.empty()) appendCsvNumber(text += ',', r.elbow_rad[i] * kDegPerRad);
    if (!r.truth.empty()) {
      const ArmTruth& t = r.truth[i];
      const Eigen::Quaterniond& q = t.q_G_from_upperarm;
      for (const double c : {q.w(), q.x(), q.y(), q.z()}) appendCsvNumber(text += ',', c);
      appendCsvNumber(text += ',', t.elbow_rad * kDegPerRad);
      for (int k = 0; k < 3; ++k) appendCsvNumber(text += ',', t.elbow_G_m(k));
      for (int k = 0; k < 3; ++k) appendCsvNumber(text += ',', t.wrist_G_m(k));
    }
    text += '\n';
  }
  for (; next_reset != resets.end(); ++next_reset) text += yawResetLine(*next_reset);
  writeTextFile(file, text);
}

ArmRecording readArmRecording(const std::filesystem::path& file) {
  return parseArmRecording(readCsvText(file), file.string());
}

ArmRecording parseArmRecording(std::string_view text, std::string_view display_name) {
  ArmRecording out;
  ImuRecording imu = parseImuCsv(text, display_name);  // IMU columns and the truth quaternion, validated
  out.samples = std::move(imu.samples);
  std::vector<std::string_view> optional = {"pot_raw", "elbow_deg"};
  optional.insert(optional.end(), std::begin(kTruthPositionColumns), std::end(kTruthPositionColumns));
  const CsvColumns extra = parseCsvColumns(text, display_name, std::span<const std::string_view>{}, optional);

  if (const auto index = extra.indexOf("pot_raw")) {
    const auto& counts = extra.values[*index];
    out.pot_raw.reserve(counts.size());
    for (std::size_t row = 0; row < counts.size(); ++row) {
      const double c = counts[row];
      if (!(c >= 0.0 && c <= 65535.0) || c != std::floor(c)) {
        throw extra.cellError(*index, row, "pot_raw is not ADC counts", "a whole number in [0, 65535]");
      }
      out.pot_raw.push_back(static_cast<int>(c));
    }
  }
  if (const auto* degrees = extra.find("elbow_deg")) {
    for (const double d : *degrees) out.elbow_rad.push_back(d * kRadPerDeg);
  }
  // Truth: the quaternion (from readImuCsv) and the positions come as one set.
  std::size_t position_columns = 0;
  for (const auto name : kTruthPositionColumns) position_columns += extra.find(name) ? 1 : 0;
  const bool has_q = !imu.truth_q_world_from_sensor.empty();
  if (position_columns != 0 || has_q) {
    if (position_columns != std::size(kTruthPositionColumns) || !has_q) {
      throw CsvError(std::string(display_name), extra.header_line, 0, "", "an incomplete set of truth columns",
                     "all of true_q_w..z, true_elbow_deg, true_elbow_x..z, true_wrist_x..z, or none");
    }
    const auto col = [&](std::string_view name) -> const std::vector<double>& { return *extra.find(name); };
    out.truth.resize(out.samples.size());
    for (std::size_t i = 0; i < out.samples.size(); ++i) {
      ArmTruth& t = out.truth[i];
      t.q_G_from_upperarm = imu.truth_q_world_from_sensor[i];
      t.elbow_rad = col("true_elbow_deg")[i] * kRadPerDeg;
      t.elbow_G_m = {col("true_elbow_x")[i], col("true_elbow_y")[i], col("true_elbow_z")[i]};
      t.wrist_G_m = {col("true_wrist_x")[i], col("true_wrist_y")[i], col("true_wrist_z")[i]};
    }
  }
  out.yaw_reset_t_s = parseYawResets(text, display_name);
  return out;
}

}  // namespace armtracker::io
