// ISB shoulder angles (Wu et al. 2005): textbook poses, both arms, round trips, gimbal lock.
#include <doctest/doctest.h>

#include <random>

#include "armtracker/conventions.hpp"
#include "armtracker/kinematics/isb_angles.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "support/test_support.hpp"

using namespace armtracker;

namespace {

IsbArmAngles anglesOfSimPose(double plane_deg, double elevation_deg, double twist_deg) {
  sim::JointPose p;
  p.plane_rad = plane_deg * kRadPerDeg;
  p.elevation_rad = elevation_deg * kRadPerDeg;
  p.axial_rad = twist_deg * kRadPerDeg;
  return isbArmAngles(sim::shoulderRotation(p), 0.3, ArmSide::kRight);
}

// The elbow's direction from the shoulder, in G, for a pose of that arm.
Eigen::Vector3d elbowDirection(const Eigen::Quaterniond& q, ArmSide side) {
  ArmGeometry g;
  g.side = side;
  return armPose(q, 0.0, g).elbow_world_m.normalized();
}

}  // namespace

TEST_CASE("ISB: arm hanging at the side, hinge lateral: elevation 0, all angles 0") {
  const IsbArmAngles a = anglesOfSimPose(0, 0, 0);
  CHECK(std::abs(a.elevation_rad) < 1e-12);
  CHECK(std::abs(a.plane_of_elevation_rad) < 1e-12);
  CHECK(std::abs(a.axial_rotation_rad) < 1e-12);
  CHECK(a.elbow_flexion_rad == 0.3);
}

TEST_CASE("ISB: T-pose (identity) is 90° abduction in the frontal plane, for both arms") {
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const IsbArmAngles a = isbArmAngles(Eigen::Quaterniond::Identity(), 0.0, side);
    CHECK(a.plane_of_elevation_rad * kDegPerRad == doctest::Approx(0.0).scale(1));
    CHECK(a.elevation_rad * kDegPerRad == doctest::Approx(90.0));
    CHECK(a.axial_rotation_rad * kDegPerRad == doctest::Approx(0.0).scale(1));
  }
}

TEST_CASE("ISB: forward flexion 90° gives plane 90°, elevation 90°, axial −90° (the Y-X-Y property)") {
  const IsbArmAngles a = anglesOfSimPose(90, 90, 0);
  CHECK(a.plane_of_elevation_rad * kDegPerRad == doctest::Approx(90.0));
  CHECK(a.elevation_rad * kDegPerRad == doctest::Approx(90.0));
  CHECK(a.axial_rotation_rad * kDegPerRad == doctest::Approx(-90.0));
  // And the elbow really is in front of the shoulder (+y_G).
  sim::JointPose p;
  p.plane_rad = kPi / 2;
  p.elevation_rad = kPi / 2;
  CHECK((elbowDirection(sim::shoulderRotation(p), ArmSide::kRight) - Eigen::Vector3d::UnitY()).norm() < 1e-12);
}

TEST_CASE("ISB: extension behind the body has plane −90°, overhead is elevation 180°") {
  const IsbArmAngles back = anglesOfSimPose(-90, 40, 0);
  CHECK(back.plane_of_elevation_rad * kDegPerRad == doctest::Approx(-90.0));
  CHECK(back.elevation_rad * kDegPerRad == doctest::Approx(40.0));
  const IsbArmAngles up = anglesOfSimPose(0, 180, 0);
  CHECK(up.elevation_rad * kDegPerRad == doctest::Approx(180.0));
  CHECK(std::abs(up.plane_of_elevation_rad) < 1e-12);  // gimbal lock: the hint (0)
}

TEST_CASE("ISB: internal rotation is positive (sim's twist about +x_u is external for a right arm)") {
  // From the hanging arm, a twist γ_sim about the humerus axis +x_u (pointing distally) is
  // −γ_sim about ISB's Y_h (pointing proximally). Abducted 45° in the frontal plane, φ = 0.
  const IsbArmAngles a = anglesOfSimPose(0, 45, 30);
  CHECK(a.plane_of_elevation_rad * kDegPerRad == doctest::Approx(0.0).scale(1));
  CHECK(a.elevation_rad * kDegPerRad == doctest::Approx(45.0));
  CHECK(a.axial_rotation_rad * kDegPerRad == doctest::Approx(-30.0));
}

TEST_CASE("ISB: a left arm's mirror pose gives the same angles, its elbow on the left") {
  std::mt19937 rng(11);  // fixed seed
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Quaterniond q_right = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Quaterniond q_left(q_right.w(), q_right.x(), -q_right.y(), -q_right.z());
    const Eigen::Vector3d d_right = elbowDirection(q_right, ArmSide::kRight);
    const Eigen::Vector3d d_left = elbowDirection(q_left, ArmSide::kLeft);
    CHECK((d_left - Eigen::Vector3d(-d_right.x(), d_right.y(), d_right.z())).norm() < 1e-12);
    const IsbArmAngles r = isbArmAngles(q_right, 0.0, ArmSide::kRight);
    const IsbArmAngles l = isbArmAngles(q_left, 0.0, ArmSide::kLeft);
    CHECK(l.plane_of_elevation_rad == doctest::Approx(r.plane_of_elevation_rad).epsilon(1e-9));
    CHECK(l.elevation_rad == doctest::Approx(r.elevation_rad).epsilon(1e-9));
    CHECK(l.axial_rotation_rad == doctest::Approx(r.axial_rotation_rad).epsilon(1e-9));
  }
}

TEST_CASE("ISB: angles → rotation → angles, and rotation → angles → rotation, both arms") {
  std::mt19937 rng(5);  // fixed seed
  std::uniform_real_distribution<double> plane(-179.0, 179.0), elevation(0.5, 179.5), axial(-179.0, 179.0);
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    for (int i = 0; i < 200; ++i) {
      IsbArmAngles a;
      a.plane_of_elevation_rad = plane(rng) * kRadPerDeg;
      a.elevation_rad = elevation(rng) * kRadPerDeg;
      a.axial_rotation_rad = axial(rng) * kRadPerDeg;
      const Eigen::Quaterniond q = upperArmRotationFromIsb(a, side);
      const IsbArmAngles b = isbArmAngles(q, 0.0, side);
      // 1e-7 rad: atan2 of products near sin β = sin 0.5° amplifies rounding by ~1/sin β.
      CHECK(std::abs(b.plane_of_elevation_rad - a.plane_of_elevation_rad) < 1e-7);
      CHECK(std::abs(b.elevation_rad - a.elevation_rad) < 1e-7);
      CHECK(std::abs(b.axial_rotation_rad - a.axial_rotation_rad) < 1e-7);
      // 1e-5°: the acos-based angle between rotations resolves ~1e-8 rad.
      CHECK(test::angleDeg(upperArmRotationFromIsb(b, side), q) < 1e-5);
    }
  }
}

TEST_CASE("ISB: at gimbal lock the hint fixes the plane and the angles still rebuild the rotation") {
  for (const double elevation_deg : {0.0, 180.0}) {
    for (const double hint_deg : {0.0, 35.0, -120.0}) {
      IsbArmAngles a;
      a.plane_of_elevation_rad = 20.0 * kRadPerDeg;
      a.elevation_rad = elevation_deg * kRadPerDeg;
      a.axial_rotation_rad = 50.0 * kRadPerDeg;
      const Eigen::Quaterniond q = upperArmRotationFromIsb(a, ArmSide::kRight);
      const IsbArmAngles b = isbArmAngles(q, 0.0, ArmSide::kRight, hint_deg * kRadPerDeg);
      CAPTURE(elevation_deg);
      CAPTURE(hint_deg);
      CHECK(b.plane_of_elevation_rad * kDegPerRad == doctest::Approx(hint_deg));
      CHECK(test::angleDeg(upperArmRotationFromIsb(b, ArmSide::kRight), q) < 1e-5);  // acos resolution
    }
  }
  const IsbArmAngles nan = isbArmAngles(Eigen::Quaterniond(std::nan(""), 0, 0, 0), 0.0, ArmSide::kRight);
  CHECK(std::isnan(nan.elevation_rad));
}
