#pragma once
// The project's recording format (the ArmRecording of tracking/arm_recording.hpp as a file): one CSV row per sample of the arm tracker, the same columns
// for simulated and (later) live recordings.
//
//   t                          s, sample time
//   gyr_x, gyr_y, gyr_z        rad/s, sensor frame
//   acc_x, acc_y, acc_z        m/s², sensor frame (specific force: +g up at rest)
//   mag_x, mag_y, mag_z        µT, sensor frame
//   pot_raw                    elbow potentiometer, ADC counts (optional)
//   elbow_deg                  measured elbow flexion, deg (optional; used instead of pot_raw)
//   true_q_w, true_q_x, true_q_y, true_q_z   truth q_G_from_upperarm (optional, all or none)
//   true_elbow_deg             true elbow flexion, deg (optional)
//   true_elbow_x, _y, _z       true elbow position in G, m, shoulder at the origin (optional)
//   true_wrist_x, _y, _z       true wrist position in G, m (optional)
//
// G is the paper's frame (Fig. 1): the upper-arm frame during the initial T-pose.
//
// Yaw resets (docs/tracking.md, "Yaw reset") are comment lines, so that a reader that does not
// know them (csv_table.hpp skips '#' lines) reads the samples as before and an old recording is
// a recording without resets:
//   # yaw_reset t_s=12.34
// anywhere after the header; t_s is on the t column's clock, written exactly (appendCsvNumber).
// The reset applies at the first sample with t ≥ t_s (yawResetSamples, tracking/arm_recording.hpp); the writers put the
// line just before that sample's row.
#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "armtracker/io/imu_csv.hpp"
#include "armtracker/tracking/arm_recording.hpp"

namespace armtracker::io {

// The comment line of a yaw reset at t_s, with its '\n': "# yaw_reset t_s=12.34\n".
std::string yawResetLine(double t_s);

// Throws std::invalid_argument if the per-sample vectors that are not empty differ in length
// from samples, and std::runtime_error naming the file if it cannot be written.
void writeArmRecording(const std::filesystem::path& file, const ArmRecording& recording);

// Reads a recording; the IMU columns are required (readImuCsv's rules), the rest optional.
// Throws CsvError naming file, line and column for a malformed or incomplete file: a
// pot_raw that is not a whole number in [0, 65535], a partial set of truth columns, a truth
// quaternion that is not unit, or a yaw_reset comment without a finite t_s.
ArmRecording readArmRecording(const std::filesystem::path& file);
// The same, for text already in memory; `display_name` stands for the file in errors.
ArmRecording parseArmRecording(std::string_view text, std::string_view display_name);

}  // namespace armtracker::io
