// Exports of a tracked (simulated) recording: BVH re-read and its forward kinematics checked
// against the tracked arm; the ISB angles CSV against the angles of the track and the truth.
#include <doctest/doctest.h>

#include <cmath>

#include "armtracker/conventions.hpp"
#include "armtracker/export/angles_csv.hpp"
#include "armtracker/export/bvh.hpp"
#include "armtracker/io/csv_table.hpp"
#include "armtracker/kinematics/isb_angles.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"

using namespace armtracker;

namespace {

struct Tracked {
  ArmRecording recording;
  ArmTrack track;
};

Tracked trackSimulated(sim::Motion motion, ArmSide side, double seconds, unsigned seed) {
  sim::MotionSpec spec;
  spec.motion = motion;
  spec.duration_s = seconds;
  spec.seed = seed;
  ArmTrackingParams params;
  params.geometry.side = side;
  Tracked t;
  t.recording = sim::toRecording(
      sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{}, params.geometry, seconds, seed));
  t.track = trackRecording(t.recording, params);
  return t;
}

}  // namespace

TEST_CASE("BVH: re-read, forward kinematics gives the tracked elbow and wrist at every frame") {
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const std::string side_name = side == ArmSide::kRight ? "right" : "left";
    CAPTURE(side_name);
    const Tracked t = trackSimulated(sim::Motion::kHandToMouth, side, 12.0, 4);
    ArmGeometry geometry;
    geometry.side = side;
    const double dt = exports::medianSampleInterval_s(t.track);
    CHECK(dt == doctest::Approx(0.01));
    const exports::BvhFile bvh = exports::parseBvh(exports::bvhText(t.track, geometry, dt), "test.bvh");
    REQUIRE(bvh.frames.size() == t.track.t_s.size());
    CHECK(bvh.frame_time_s == doctest::Approx(dt));
    const std::string prefix = side == ArmSide::kRight ? "Right" : "Left";
    for (const char* name : {"Hips", "Spine", "Chest", "Neck", "Head", "RightShoulder", "LeftArm", "RightForeArm",
                             "LeftHand", "RightUpLeg", "LeftLeg", "RightFoot"}) {
      CHECK(bvh.indexOf(name) >= 0);
    }
    const int shoulder = bvh.indexOf(prefix + "Arm");
    const int elbow = bvh.indexOf(prefix + "ForeArm");
    const int wrist = bvh.indexOf(prefix + "Hand");
    double max_error_m = 0.0;
    for (std::size_t f = 0; f < bvh.frames.size(); ++f) {
      const auto p = bvh.jointPositions(f);
      const Eigen::Vector3d elbow_G = exports::gFromYUp(p[static_cast<std::size_t>(elbow)] - p[static_cast<std::size_t>(shoulder)]);
      const Eigen::Vector3d wrist_G = exports::gFromYUp(p[static_cast<std::size_t>(wrist)] - p[static_cast<std::size_t>(shoulder)]);
      max_error_m = std::max({max_error_m, (elbow_G - t.track.elbow_G_m[f]).norm(), (wrist_G - t.track.wrist_G_m[f]).norm()});
    }
    MESSAGE("BVH forward kinematics vs tracked positions: max error " << max_error_m * 1e6 << " um");
    // 1e-5 m: angles are written with 6 decimals of a degree (≤ 1e-8 rad), positions to 1 µm.
    CHECK(max_error_m < 1e-5);
    // Sanity against the truth: the tracker's wrist error is centimetres, not the export's.
    const auto& truth = t.recording.truth;
    double sum = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) sum += (t.track.wrist_G_m[i] - truth[i].wrist_G_m).squaredNorm();
    CHECK(std::sqrt(sum / static_cast<double>(truth.size())) < 0.10);  // the paper's 10 cm
  }
}

TEST_CASE("BVH: a coarser frame time resamples, the hierarchy's rest pose is the T-pose") {
  const Tracked t = trackSimulated(sim::Motion::kReachForward, ArmSide::kRight, 6.0, 2);
  const exports::BvhFile bvh = exports::parseBvh(exports::bvhText(t.track, ArmGeometry{}, 1.0 / 30.0), "x.bvh");
  CHECK(bvh.frames.size() == static_cast<std::size_t>(std::floor((t.track.t_s.back() - t.track.t_s.front()) * 30.0 + 1e-9)) + 1);
  // In frame 0 (the still T-pose) the right hand is straight out to the right: −X in BVH.
  const auto p = bvh.jointPositions(0);
  const Eigen::Vector3d arm = p[static_cast<std::size_t>(bvh.indexOf("RightHand"))] - p[static_cast<std::size_t>(bvh.indexOf("RightArm"))];
  CHECK(arm.x() < -0.5);
  CHECK(std::abs(arm.y()) < 0.05);  // 5 cm: the T-pose as tracked (still, aligned)
}

TEST_CASE("BVH reader: malformed files name the line and what was expected") {
  const auto error = [](const std::string& text) {
    try {
      exports::parseBvh(text, "bad.bvh");
    } catch (const exports::BvhError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n}\n";
  CHECK(error(head + "MOTION\nFrames: 2\nFrame Time: 0.01\n0 0 0\n0 0\n") ==
        "bad.bvh:11: end of file, expected a channel value (one per channel per frame)");
  CHECK(error("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 x 0\n") == "bad.bvh:4: 'x' is not a number, expected an OFFSET coordinate");
  CHECK(error("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Wrotation Yrotation\n") ==
        "bad.bvh:5: channel 'Wrotation', expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation");
  CHECK(error(head + "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0 7\n") ==
        "bad.bvh:10: '7' after the last frame, expected the end of the file");
}

TEST_CASE("angles CSV: equals the ISB angles of the track, and follows the truth's") {
  const Tracked t = trackSimulated(sim::Motion::kShoulderFlexion, ArmSide::kRight, 20.0, 1);
  const std::string text = exports::isbAnglesCsvText(t.track, ArmSide::kRight);
  const io::CsvColumns c = io::parseCsvColumns(text, "angles.csv",
                                               {"t", "plane_of_elevation_deg", "elevation_deg", "axial_rotation_deg", "elbow_flexion_deg"});
  REQUIRE(c.rows() == t.track.t_s.size());
  double sq_elevation = 0.0, sq_elbow = 0.0, sq_plane = 0.0;
  std::size_t n_plane = 0;
  double plane_hint = 0.0;
  for (std::size_t i = 0; i < c.rows(); ++i) {
    const IsbArmAngles a = isbArmAngles(t.track.q_G_from_upperarm[i], t.track.elbow_rad[i], ArmSide::kRight, plane_hint);
    plane_hint = a.plane_of_elevation_rad;
    CHECK(c.values[0][i] == t.track.t_s[i]);
    // 10 significant digits in the file.
    CHECK(c.values[2][i] == doctest::Approx(a.elevation_rad * kDegPerRad).epsilon(1e-9));
    CHECK(c.values[4][i] == doctest::Approx(a.elbow_flexion_rad * kDegPerRad).epsilon(1e-9));
    const auto& truth = t.recording.truth[i];
    const IsbArmAngles ta = isbArmAngles(truth.q_G_from_upperarm, truth.elbow_rad, ArmSide::kRight);
    sq_elevation += std::pow(c.values[2][i] - ta.elevation_rad * kDegPerRad, 2);
    sq_elbow += std::pow(c.values[4][i] - ta.elbow_flexion_rad * kDegPerRad, 2);
    // The plane is meaningful only away from the hanging arm.
    if (ta.elevation_rad > 30.0 * kRadPerDeg) {
      sq_plane += std::pow(std::remainder(c.values[1][i] - ta.plane_of_elevation_rad * kDegPerRad, 360.0), 2);
      ++n_plane;
    }
  }
  const double n = static_cast<double>(c.rows());
  const double rmse_elevation = std::sqrt(sq_elevation / n), rmse_elbow = std::sqrt(sq_elbow / n);
  const double rmse_plane = std::sqrt(sq_plane / static_cast<double>(std::max<std::size_t>(n_plane, 1)));
  MESSAGE("angles vs truth RMSE: elevation " << rmse_elevation << " deg, plane " << rmse_plane << " deg (" << n_plane
                                              << " samples above 30 deg), elbow " << rmse_elbow << " deg");
  REQUIRE(n_plane > 100);
  CHECK(rmse_elevation < 5.0);  // the tracker's orientation error is a few degrees
  CHECK(rmse_plane < 10.0);
  CHECK(rmse_elbow < 5.0);
}
