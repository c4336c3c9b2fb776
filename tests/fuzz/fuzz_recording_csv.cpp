// libFuzzer target: the recording readers (csv_table's parser under parseArmRecording and
// parseImuCsv, the in-memory halves of readArmRecording and readImuCsv) on any bytes.
// Invariants: no crash or sanitizer report; the only exception is CsvError, naming the
// input and a line that exists; what is accepted is consistent (one truth / pot / elbow
// value per sample, unit truth quaternions, the bare column parser agrees on the row count).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/csv_table.hpp"
#include "armtracker/io/imu_csv.hpp"

using namespace armtracker::io;

namespace {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

constexpr std::string_view kName = "fuzz.csv";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t lines = 1;
  for (const char c : text) lines += c == '\n' ? 1 : 0;
  const auto named = [&](const CsvError& e) { check(e.file() == kName && e.line() <= lines); };
  try {
    const armtracker::ArmRecording r = parseArmRecording(text, kName);
    check(r.pot_raw.empty() || r.pot_raw.size() == r.samples.size());
    check(r.elbow_rad.empty() || r.elbow_rad.size() == r.samples.size());
    check(r.truth.empty() || r.truth.size() == r.samples.size());
    for (const int pot : r.pot_raw) check(pot >= 0 && pot <= 65535);
    for (const armtracker::ArmTruth& truth : r.truth) {
      if (truth.q_G_from_upperarm.coeffs().allFinite()) check(std::abs(truth.q_G_from_upperarm.norm() - 1.0) < 0.02);
    }
    const CsvColumns table = parseCsvColumns(text, kName, {"t"});
    check(table.rows() == r.samples.size());
  } catch (const CsvError& e) {
    named(e);
  }
  try {
    const ImuRecording r = parseImuCsv(text, kName);
    check(r.truth_q_world_from_sensor.empty() || r.truth_q_world_from_sensor.size() == r.samples.size());
    check(r.movement.empty() || r.movement.size() == r.samples.size());
    for (const unsigned char m : r.movement) check(m == 0 || m == 1);
  } catch (const CsvError& e) {
    named(e);
  }
  return 0;
}
