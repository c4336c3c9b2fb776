// Arm kinematics, paper eqs. (5)–(8): hand-computed poses and properties over random
// upper-arm orientations.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "armtracker/conventions.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"
#include "armtracker/math/so3.hpp"

namespace {

using armtracker::ArmGeometry;
using armtracker::ArmPose;
using armtracker::ArmSide;
using armtracker::armPose;
using armtracker::kPi;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// Positions are ~0.5 m built from a handful of double operations: a few ulps of 0.5 m.
constexpr double kPositionTolM = 1e-12;
// Angles recovered through atan2 of such positions: a few ulps of π.
constexpr double kAngleTolRad = 1e-12;

ArmGeometry geometry(ArmSide side) {
  ArmGeometry g;
  g.upper_arm_length_m = 0.31;
  g.forearm_length_m = 0.27;
  g.side = side;
  return g;
}

Quaterniond aboutAxis(double angle_rad, const Vector3d& axis) {
  return Quaterniond(Eigen::AngleAxisd(angle_rad, axis.normalized()));
}

// Sign-invariant angle between two rotations, rad. atan2 of the error quaternion's parts
// rather than so3::angleBetween's acos, which resolves no finer than ~1e-8 rad near 0.
double angleRad(const Quaterniond& a, const Quaterniond& b) {
  const Quaterniond error = a.normalized() * b.normalized().conjugate();
  return 2.0 * std::atan2(error.vec().norm(), std::abs(error.w()));
}

bool near(const Vector3d& a, const Vector3d& b, double tol = kPositionTolM) {
  return (a - b).norm() <= tol;
}

Quaterniond randomRotation(std::mt19937& random) {
  std::normal_distribution<double> normal;
  return Quaterniond(normal(random), normal(random), normal(random), normal(random)).normalized();
}

// The mirror image across the body's sagittal plane x = 0 (M = diag(-1, 1, 1)): a rotation R
// becomes M R M, which for a quaternion (w, x, y, z) is (w, x, -y, -z).
Quaterniond mirrored(const Quaterniond& q) { return Quaterniond(q.w(), q.x(), -q.y(), -q.z()); }
Vector3d mirrored(const Vector3d& p) { return Vector3d(-p.x(), p.y(), p.z()); }

}  // namespace

TEST_CASE("Kinematics: T-pose puts elbow and wrist along +x (right) or -x (left)") {
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const ArmGeometry g = geometry(side);
    const double sign = side == ArmSide::kRight ? 1.0 : -1.0;
    const ArmPose pose = armPose(Quaterniond::Identity(), 0.0, g);
    CHECK(near(pose.elbow_world_m, Vector3d(sign * 0.31, 0, 0)));
    CHECK(near(pose.wrist_world_m, Vector3d(sign * (0.31 + 0.27), 0, 0)));
    CHECK(angleRad(pose.q_world_from_forearm, Quaterniond::Identity()) < kAngleTolRad);
  }
}

TEST_CASE("Kinematics: 90 degree flexion in T-pose turns the forearm to +y on both arms") {
  // Right: Rz(+90°) takes +x to +y. Left: Rz(-90°) takes -x to +y. Wrist (±l_u, l_f, 0).
  const ArmPose right = armPose(Quaterniond::Identity(), kPi / 2, geometry(ArmSide::kRight));
  CHECK(near(right.elbow_world_m, Vector3d(0.31, 0, 0)));
  CHECK(near(right.wrist_world_m, Vector3d(0.31, 0.27, 0)));
  CHECK(angleRad(right.q_world_from_forearm, aboutAxis(kPi / 2, Vector3d::UnitZ())) < kAngleTolRad);

  const ArmPose left = armPose(Quaterniond::Identity(), kPi / 2, geometry(ArmSide::kLeft));
  CHECK(near(left.elbow_world_m, Vector3d(-0.31, 0, 0)));
  CHECK(near(left.wrist_world_m, Vector3d(-0.31, 0.27, 0)));
  CHECK(angleRad(left.q_world_from_forearm, aboutAxis(-kPi / 2, Vector3d::UnitZ())) < kAngleTolRad);
}

TEST_CASE("Kinematics: arm hanging down, elbow flexed 90 degrees, hand forward") {
  // G: x right (the right arm's direction in T-pose), y forward, z up (z_G is the hinge
  // in T-pose). Lowering the right arm to the side is +90° about y: Ry(φ)·x = (cos φ, 0,
  // -sin φ) = (0, 0, -1), and it takes the hinge z_G to Ry·z = (sin φ, 0, cos φ) = +x
  // (eq. 8). Flexing 90° about +x turns the forearm from -z to Rx(90°)·(0, 0, -1) = (0, 1, 0):
  // elbow (0, 0, -l_u), wrist (0, l_f, -l_u).
  const Quaterniond q_right_down = aboutAxis(kPi / 2, Vector3d::UnitY());
  const ArmPose right_straight = armPose(q_right_down, 0.0, geometry(ArmSide::kRight));
  CHECK(near(right_straight.elbow_world_m, Vector3d(0, 0, -0.31)));
  CHECK(near(right_straight.wrist_world_m, Vector3d(0, 0, -0.58)));
  const ArmPose right = armPose(q_right_down, kPi / 2, geometry(ArmSide::kRight));
  CHECK(near(right.elbow_world_m, Vector3d(0, 0, -0.31)));
  CHECK(near(right.wrist_world_m, Vector3d(0, 0.27, -0.31)));

  // The left arm lowers the other way, -90° about y: Ry(-90°)·(-x) = (0, 0, -1), hinge
  // Ry(-90°)·z = -x; flexion is -θ about -x, i.e. +90° about +x: forearm -z → +y again.
  const Quaterniond q_left_down = aboutAxis(-kPi / 2, Vector3d::UnitY());
  const ArmPose left = armPose(q_left_down, kPi / 2, geometry(ArmSide::kLeft));
  CHECK(near(left.elbow_world_m, Vector3d(0, 0, -0.31)));
  CHECK(near(left.wrist_world_m, Vector3d(0, 0.27, -0.31)));
}

TEST_CASE("Kinematics: random poses keep segment lengths, elbow angle and hinge plane") {
  constexpr unsigned kSeed = 5;
  MESSAGE("seed " << kSeed);
  std::mt19937 random(kSeed);
  std::uniform_real_distribution<double> flexion(0.0, kPi);
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const ArmGeometry g = geometry(side);
    const double sign = side == ArmSide::kRight ? 1.0 : -1.0;
    for (int trial = 0; trial < 500; ++trial) {
      const Quaterniond q_u = randomRotation(random);
      const double theta_rad = trial == 0 ? 0.0 : (trial == 1 ? kPi : flexion(random));
      const ArmPose pose = armPose(q_u, theta_rad, g);
      const Vector3d upper_arm_m = pose.elbow_world_m;  // shoulder at the origin
      const Vector3d forearm_m = pose.wrist_world_m - pose.elbow_world_m;
      const Vector3d z_imu_world = q_u * Vector3d::UnitZ();

      CHECK(upper_arm_m.norm() == doctest::Approx(g.upper_arm_length_m).epsilon(1e-14));
      CHECK(forearm_m.norm() == doctest::Approx(g.forearm_length_m).epsilon(1e-14));
      // Flexion θ turns the forearm away from the straight line by θ: the angle between the
      // segment directions is θ, with the turn about +z_IMU (right) or -z_IMU (left).
      const Vector3d cross = upper_arm_m.cross(forearm_m);
      const double angle_rad = std::atan2(cross.norm(), upper_arm_m.dot(forearm_m));
      CHECK(std::abs(angle_rad - theta_rad) < kAngleTolRad);
      CHECK(cross.dot(z_imu_world) * sign >= -kPositionTolM);
      // Both segments lie in the plane through the shoulder and the elbow normal to the hinge.
      CHECK(std::abs(forearm_m.dot(z_imu_world)) < kPositionTolM);
      CHECK(std::abs(upper_arm_m.dot(z_imu_world)) < kPositionTolM);
      // q_f carries the forearm: its ±x is the forearm, its z is still the hinge, and in the
      // body frame it is q_u followed by the elbow turn: q_f = q_u ⊗ Rz(±θ).
      CHECK(near(pose.q_world_from_forearm * Vector3d(sign * g.forearm_length_m, 0, 0), forearm_m));
      CHECK(near(pose.q_world_from_forearm * Vector3d::UnitZ(), z_imu_world, 1e-14));
      CHECK(angleRad(pose.q_world_from_forearm,
                     q_u * aboutAxis(sign * theta_rad, Vector3d::UnitZ())) < kAngleTolRad);
      CHECK(std::abs(pose.q_world_from_forearm.norm() - 1.0) < 1e-14);
    }
  }
}

TEST_CASE("Kinematics: the left arm is the mirror image of the right arm") {
  constexpr unsigned kSeed = 11;
  MESSAGE("seed " << kSeed);
  std::mt19937 random(kSeed);
  std::uniform_real_distribution<double> flexion(0.0, kPi);
  for (int trial = 0; trial < 200; ++trial) {
    const Quaterniond q_right = randomRotation(random);
    const double theta_rad = flexion(random);
    const ArmPose right = armPose(q_right, theta_rad, geometry(ArmSide::kRight));
    const ArmPose left = armPose(mirrored(q_right), theta_rad, geometry(ArmSide::kLeft));
    CHECK(near(left.elbow_world_m, mirrored(right.elbow_world_m)));
    CHECK(near(left.wrist_world_m, mirrored(right.wrist_world_m)));
  }
}

TEST_CASE("Kinematics: near-identity and non-unit upper-arm quaternions") {
  const ArmGeometry g = geometry(ArmSide::kRight);
  // 1e-8 rad about z moves the elbow by l_u · 1e-8 along y.
  const ArmPose tiny = armPose(armtracker::so3::exp(Vector3d(0, 0, 1e-8)), 0.0, g);
  CHECK(near(tiny.elbow_world_m, Vector3d(0.31, 0.31e-8, 0), 1e-15));
  // A filter's quaternion that has drifted off unit norm does not stretch the arm.
  const Quaterniond q_u = aboutAxis(0.7, Vector3d(1, 2, 3));
  const Quaterniond q_scaled(2.0 * q_u.w(), 2.0 * q_u.x(), 2.0 * q_u.y(), 2.0 * q_u.z());
  const ArmPose unit = armPose(q_u, 0.4, g);
  const ArmPose scaled = armPose(q_scaled, 0.4, g);
  CHECK(near(scaled.elbow_world_m, unit.elbow_world_m));
  CHECK(near(scaled.wrist_world_m, unit.wrist_world_m));
  CHECK(std::abs(scaled.q_world_from_upperarm.norm() - 1.0) < 1e-15);
}

TEST_CASE("Kinematics: ArmGeometry::validate names the field and the value") {
  CHECK_NOTHROW(ArmGeometry{}.validate());
  ArmGeometry longest;
  longest.upper_arm_length_m = 1.5;
  CHECK_NOTHROW(longest.validate());

  for (const double bad : {0.0, -0.3, 1.6, std::nan(""), HUGE_VAL}) {
    ArmGeometry upper;
    upper.upper_arm_length_m = bad;
    ArmGeometry fore;
    fore.forearm_length_m = bad;
    try {
      upper.validate();
      FAIL("accepted upper_arm_length_m = " << bad);
    } catch (const std::invalid_argument& error) {
      INFO(error.what());
      CHECK(std::string(error.what()).find("upper_arm_length_m") != std::string::npos);
      CHECK(std::string(error.what()).find("expected a finite length in (0, 1.5] m") != std::string::npos);
    }
    CHECK_THROWS_WITH_AS(fore.validate(), doctest::Contains("forearm_length_m"), std::invalid_argument);
  }
  ArmGeometry odd;
  odd.forearm_length_m = 2.0;
  CHECK_THROWS_WITH_AS(odd.validate(), "ArmGeometry.forearm_length_m = 2 m, expected a finite length in (0, 1.5] m",
                       std::invalid_argument);
}
