// The yaw reset (docs/tracking.md, "Yaw reset"): OutputFrame turns G about its vertical only, so
// that the heading at the reset sample is the T-pose's; trackRecording applies a recording's
// resets from their sample on; the recording format carries them as comment lines.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/csv_table.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "armtracker/tracking/output_frame.hpp"
#include "support/test_support.hpp"
#include "support/turned_tpose.hpp"

using namespace armtracker;

namespace {

Eigen::Quaterniond randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// The gravity direction in the arm's frame: what a turn of G about its vertical leaves alone.
Eigen::Vector3d tiltOf(const Eigen::Quaterniond& q_G_from_upperarm) {
  return q_G_from_upperarm.conjugate() * Eigen::Vector3d::UnitZ();
}

}  // namespace

TEST_CASE("yaw reset: headingAboutVertical_rad is the turn about z, and 0 for the identity") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), swing(-1.2, 1.2);
  for (int k = 0; k < 200; ++k) {
    const double heading_rad = angle(rng), axis_rad = angle(rng);
    // A swing about a horizontal axis after the heading: q = R_z(h) ⊗ swing.
    const Eigen::Vector3d axis(std::cos(axis_rad), std::sin(axis_rad), 0.0);
    const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ())) *
                                 Eigen::Quaterniond(Eigen::AngleAxisd(swing(rng), axis));
    CHECK(headingAboutVertical_rad(q) == doctest::Approx(heading_rad).epsilon(1e-12));  // rounding only
    CHECK(headingAboutVertical_rad(Eigen::Quaterniond(-q.coeffs())) == doctest::Approx(heading_rad).epsilon(1e-12));
  }
  CHECK(headingAboutVertical_rad(Eigen::Quaterniond::Identity()) == 0.0);
}

TEST_CASE("yaw reset: OutputFrame zeroes the heading at the reset sample and keeps every tilt, random rotations seed 11") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    OutputFrame frame;
    frame.setReference(randomRotation(rng), randomRotation(rng));
    const OutputFrame before = frame;
    const Eigen::Quaterniond at_reset = randomRotation(rng);
    frame.resetHeading(at_reset);
    CHECK(std::abs(headingAboutVertical_rad(frame.upperArmInG(at_reset))) < 1e-12);  // rounding only
    // Every other sample: the same tilt, turned by the same angle about the vertical.
    const Eigen::Quaterniond turn = frame.q_G_from_G0();
    CHECK(std::abs(turn.x()) < 1e-15);
    CHECK(std::abs(turn.y()) < 1e-15);
    for (int k = 0; k < 10; ++k) {
      const Eigen::Quaterniond q = randomRotation(rng);
      const Eigen::Quaterniond q0 = before.upperArmInG(q), q1 = frame.upperArmInG(q);
      CHECK((tiltOf(q1) - tiltOf(q0)).norm() < 1e-12);       // unit vectors, rounding only
      // The one turn of G; component-wise, as both are the same product (the sign is defined).
      CHECK((q1.coeffs() - (turn * q0).coeffs()).norm() < 1e-12);
    }
    // A later reset replaces the earlier one: only the arm's heading then counts.
    const Eigen::Quaterniond later = randomRotation(rng);
    OutputFrame once = before;
    once.resetHeading(later);
    frame.resetHeading(later);
    CHECK((frame.q_G_from_G0().coeffs() - once.q_G_from_G0().coeffs()).norm() < 1e-12);  // same product
  }
}

TEST_CASE("yaw reset: in a turned T-pose the heading error about the vertical drops to about 0, tilt kept to 1e-9") {
  ArmRecording recording = test::turnedTPoseRecording(5);
  ArmTrackingParams params;
  params.lever_arm_alignment = false;  // the reset alone turns G about the vertical
  const ArmTrack plain = trackRecording(recording, params);
  recording.yaw_reset_t_s = {test::kTurnedTPoseResetS};
  const ArmTrack reset = trackRecording(recording, params);
  const std::vector<std::size_t> at = yawResetSamples(recording);
  REQUIRE(at.size() == 1);
  const std::size_t k = at.front();
  REQUIRE(reset.yaw_reset_indices == std::vector<std::size_t>{k});
  CHECK(recording.samples[k].t_s >= test::kTurnedTPoseResetS);
  CHECK(recording.samples[k - 1].t_s < test::kTurnedTPoseResetS);

  // Before it, nothing changed.
  for (std::size_t i = 0; i < k; ++i) {
    REQUIRE(reset.q_G_from_upperarm[i].coeffs() == plain.q_G_from_upperarm[i].coeffs());
    REQUIRE(reset.wrist_G_m[i] == plain.wrist_G_m[i]);
  }
  // At it the heading is the T-pose's, 0; in the old G it was the person's turn.
  const double heading_before_deg = headingAboutVertical_rad(plain.q_G_from_upperarm[k]) * kDegPerRad;
  const double truth_heading_rad = headingAboutVertical_rad(recording.truth[k].q_G_from_upperarm);
  MESSAGE("heading at the reset: estimate " << heading_before_deg << " deg, truth " << truth_heading_rad * kDegPerRad << " deg");
  CHECK(std::abs(heading_before_deg) > 30.0);  // the turn is 40°: the reset has something to do
  CHECK(std::abs(headingAboutVertical_rad(reset.q_G_from_upperarm[k])) < 1e-12);  // rounding only

  // From it on: the tilt, the elbow angle and the vertical positions are as before; against the
  // truth in the re-aligned G (turned by the truth's heading at the reset) the heading error is
  // about 0 through the rest of the T-pose.
  const Eigen::Quaterniond truth_turn(Eigen::AngleAxisd(-truth_heading_rad, Eigen::Vector3d::UnitZ()));
  double worst_tilt_rad = 0.0, worst_error_deg = 0.0, worst_height_m = 0.0;
  for (std::size_t i = k; i < reset.t_s.size(); ++i) {
    const Eigen::Vector3d a = tiltOf(reset.q_G_from_upperarm[i]), b = tiltOf(plain.q_G_from_upperarm[i]);
    worst_tilt_rad = std::max(worst_tilt_rad, std::atan2(a.cross(b).norm(), a.dot(b)));
    worst_height_m = std::max(worst_height_m, std::abs(reset.wrist_G_m[i].z() - plain.wrist_G_m[i].z()));
    CHECK(reset.elbow_rad[i] == plain.elbow_rad[i]);
    if (reset.t_s[i] <= 11.5) {
      const Eigen::Quaterniond truth = truth_turn * recording.truth[i].q_G_from_upperarm;
      const double error_deg =
          headingAboutVertical_rad(reset.q_G_from_upperarm[i] * truth.conjugate()) * kDegPerRad;
      worst_error_deg = std::max(worst_error_deg, std::abs(error_deg));
    }
  }
  MESSAGE("after the reset: worst tilt change " << worst_tilt_rad << " rad, heading error " << worst_error_deg << " deg");
  CHECK(worst_tilt_rad < 1e-9);
  CHECK(worst_height_m < 1e-12);  // positions turn about the vertical only
  // The filter's own heading error over 2.5 s of a held arm, plus the tremor the truth has at the
  // reset sample, which the reset takes for the T-pose: a degree.
  CHECK(worst_error_deg < 1.0);
}

TEST_CASE("yaw reset: a reset before G is fixed does nothing, one after the last sample applies to none") {
  ArmRecording recording = test::turnedTPoseRecording(6);
  ArmTrackingParams params;
  params.lever_arm_alignment = false;
  const ArmTrack plain = trackRecording(recording, params);
  recording.yaw_reset_t_s = {1.0, 99.0};
  const ArmTrack reset = trackRecording(recording, params);
  CHECK(yawResetSamples(recording) == std::vector<std::size_t>{100});
  CHECK(reset.yaw_reset_indices.empty());
  CHECK(reset.q_G_from_upperarm.back().coeffs() == plain.q_G_from_upperarm.back().coeffs());
}

TEST_CASE("recording format: yaw_reset comment lines round-trip, old readers skip them, a malformed one names its line") {
  ArmRecording recording = test::turnedTPoseRecording(2);
  recording.samples.resize(300);
  recording.pot_raw.resize(300);
  recording.truth.resize(300);
  recording.yaw_reset_t_s = {1.234567890123, 0.5, 50.0};
  const auto file = std::filesystem::temp_directory_path() / "armtracker-yaw-reset-roundtrip.csv";
  io::writeArmRecording(file, recording);
  const ArmRecording back = io::readArmRecording(file);
  // Written in time order (each before the row it applies at), read in file order, exactly.
  CHECK(back.yaw_reset_t_s == std::vector<double>{0.5, 1.234567890123, 50.0});
  CHECK(back.samples.size() == 300);
  CHECK(yawResetSamples(back) == yawResetSamples(recording));
  const std::string text = io::readCsvText(file);
  CHECK(text.find("# yaw_reset t_s=0.5\n") != std::string::npos);
  CHECK(text.find("# yaw_reset t_s=0.5\n0.5,") != std::string::npos);  // just before its sample's row
  std::filesystem::remove(file);

  // A recording without the lines has no resets; a line that names no time is refused.
  const std::string header = "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,pot_raw\n";
  const std::string row = "0,0,0,0,0,0,9.8,20,0,-40,300\n";
  CHECK(io::parseArmRecording(header + row, "old.csv").yaw_reset_t_s.empty());
  CHECK(io::parseArmRecording(header + "# yaw_resetting is another word\n" + row, "other.csv").yaw_reset_t_s.empty());
  CHECK_THROWS_WITH(io::parseArmRecording(header + row + "  # yaw_reset t=3\n", "bad.csv"),
                    doctest::Contains("bad.csv:3"));
  CHECK_THROWS_WITH(io::parseArmRecording(header + row + "# yaw_reset t_s=abc\n", "bad.csv"),
                    doctest::Contains("'# yaw_reset t_s=SECONDS'"));
}
