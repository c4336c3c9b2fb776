// OSC 1.0 encoding against hand-made byte vectors, and the VMC frame's Unity axes.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "armtracker/conventions.hpp"
#include "armtracker/stream/osc.hpp"
#include "armtracker/stream/vmc.hpp"
#include "support/test_support.hpp"

using namespace armtracker;
using namespace armtracker::stream;

namespace {

std::vector<std::uint8_t> bytes(std::initializer_list<int> values) {
  std::vector<std::uint8_t> out;
  for (const int v : values) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

}  // namespace

TEST_CASE("OSC: int message, address padded with one NUL to 12 bytes") {
  std::vector<std::uint8_t> out;
  appendOscMessage(out, "/VMC/Ext/OK", {std::int32_t{1}});
  const auto expected = bytes({'/', 'V', 'M', 'C', '/', 'E', 'x', 't', '/', 'O', 'K', 0,  //
                               ',', 'i', 0, 0,                                            //
                               0, 0, 0, 1});
  CHECK(out == expected);
}

TEST_CASE("OSC: a 4-byte string takes 4 NULs, float big-endian, negative int two's complement") {
  std::vector<std::uint8_t> out;
  appendOscMessage(out, "/abc", {1.0f, std::string_view("ab"), std::int32_t{-2}});
  const auto expected = bytes({'/', 'a', 'b', 'c', 0, 0, 0, 0,  //
                               ',', 'f', 's', 'i', 0, 0, 0, 0,  //
                               0x3f, 0x80, 0, 0,                //
                               'a', 'b', 0, 0,                  //
                               0xff, 0xff, 0xff, 0xfe});
  CHECK(out == expected);
}

TEST_CASE("OSC: bundle header, time tag and element size") {
  std::vector<std::uint8_t> out;
  appendOscBundleHeader(out, OscTimetag::immediate());
  appendOscBundleMessage(out, "/T", {0.5f});
  const auto expected = bytes({'#', 'b', 'u', 'n', 'd', 'l', 'e', 0,  //
                               0, 0, 0, 0, 0, 0, 0, 1,                //
                               0, 0, 0, 12,                           //
                               '/', 'T', 0, 0, ',', 'f', 0, 0, 0x3f, 0, 0, 0});
  CHECK(out == expected);
}

TEST_CASE("OSC: time tag from Unix time (NTP epoch 1900)") {
  const OscTimetag t = OscTimetag::fromUnixSeconds(1.5);
  CHECK(t.seconds == 2208988801u);
  CHECK(t.fraction == 0x80000000u);
}

TEST_CASE("VMC: Unity axes — a rotation maps by conjugation, consistent with the positions") {
  std::mt19937 rng(7);  // fixed seed
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d v(n(rng), n(rng), n(rng));
    // Rotating in G then converting equals converting both then rotating with Unity's
    // (algebraically standard) quaternion-vector product. 1e-12: rounding of a few products.
    CHECK((unityFromG(Eigen::Vector3d(q * v)) - unityFromG(q) * unityFromG(v)).norm() < 1e-12);
  }
  CHECK(unityFromG(Eigen::Vector3d(0.1, 0.2, 0.3)).isApprox(Eigen::Vector3d(0.1, 0.3, 0.2)));
}

TEST_CASE("VMC: the right elbow hinge turns the Unity forearm from +X toward +Z (forward)") {
  ArmGeometry g;
  const ArmLocalRotations local = armLocalRotations(Eigen::Quaterniond::Identity(), 90.0 * kRadPerDeg, g.side);
  const Eigen::Vector3d forearm_unity = unityFromG(local.lower_arm) * Eigen::Vector3d::UnitX();
  CHECK((forearm_unity - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
  // Left arm: the forearm runs along −X and also flexes forward.
  g.side = ArmSide::kLeft;
  const ArmLocalRotations left = armLocalRotations(Eigen::Quaterniond::Identity(), 90.0 * kRadPerDeg, g.side);
  CHECK((unityFromG(left.lower_arm) * Eigen::Vector3d(-1, 0, 0) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
}

TEST_CASE("VMC: skeleton chain reproduces the tracker's elbow and wrist (eqs. (5)-(6))") {
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    ArmGeometry g;
    g.side = side;
    const HumanoidSkeleton s = humanoidSkeleton(g);
    const Eigen::Quaterniond q = Eigen::Quaterniond(0.7, 0.3, -0.5, 0.4).normalized();
    const double theta = 1.1;
    const ArmPose truth = armPose(q, theta, g);
    const ArmLocalRotations local = armLocalRotations(q, theta, side);
    const Eigen::Vector3d elbow = local.upper_arm * s.joints[static_cast<std::size_t>(s.lower_arm)].offset_G_m;
    const Eigen::Vector3d wrist =
        elbow + (local.upper_arm * local.lower_arm) * s.joints[static_cast<std::size_t>(s.hand)].offset_G_m;
    CHECK((elbow - truth.elbow_world_m).norm() < 1e-12);
    CHECK((wrist - truth.wrist_world_m).norm() < 1e-12);
    CHECK(s.joints[static_cast<std::size_t>(s.upper_arm)].unity_bone ==
          (side == ArmSide::kRight ? "RightUpperArm" : "LeftUpperArm"));
  }
}

TEST_CASE("VMC: a left-arm skeleton sends the Left bones and the left hinge") {
  ArmGeometry g;
  g.side = ArmSide::kLeft;
  const VmcRig rig = humanoidVmcRig(humanoidSkeleton(g));
  std::vector<std::uint8_t> out;
  appendVmcBundle(out, vmcAvailability(StreamStatus::kTracking, StreamStatus::kTracking), 0.0,
                  vmcArmPose(rig, VmcMode::kNonNormalised, Eigen::Quaterniond::Identity(), 1.0), rig.side);
  const std::string text(out.begin(), out.end());
  for (const char* bone : {"LeftShoulder", "LeftUpperArm", "LeftLowerArm", "LeftHand"}) CHECK(text.find(bone) != std::string::npos);
  CHECK(text.find("Right") == std::string::npos);
  // The LowerArm message's last four floats: the hinge's quaternion, about +Y in Unity for a
  // left arm (−θ about z_G), big-endian float32.
  const std::size_t at = text.find("LeftLowerArm");
  REQUIRE(at != std::string::npos);
  const auto floatAt = [&](std::size_t k) {
    const std::size_t p = at + 16 + 4 * k;  // the name's 12 bytes + NUL padded to 16, then 7 floats
    const std::uint32_t bits = static_cast<std::uint32_t>(out[p]) << 24 | static_cast<std::uint32_t>(out[p + 1]) << 16 |
                               static_cast<std::uint32_t>(out[p + 2]) << 8 | out[p + 3];
    float v = 0.0f;
    std::memcpy(&v, &bits, 4);
    return static_cast<double>(v);
  };
  CHECK(floatAt(0) == doctest::Approx(-0.30));  // the elbow's rest offset: l_u toward the left (−X)
  CHECK(floatAt(4) == doctest::Approx(std::sin(0.5)).epsilon(1e-6));
  CHECK(floatAt(6) == doctest::Approx(std::cos(0.5)).epsilon(1e-6));
}
