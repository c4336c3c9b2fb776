// VMC's two bone forms from the rig the engine draws (non-normalised: the model's own local
// transforms; normalised: identity rest rotations), against expectations computed apart from
// the code under test: the model's node transforms, the tracker's eqs. (5)-(6) and the
// viewer's retargeter. Then /VMC/Ext/OK per tracking status, and the send rate.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include "armtracker/assets/gltf_loader.hpp"
#include "armtracker/assets/tracker_frame.hpp"
#include "armtracker/assets/vmc_rig.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/stream/pose_streamer.hpp"
#include "armtracker/stream/vmc.hpp"
#include "support/osc_reader.hpp"
#include "support/test_support.hpp"
#include "udp_test_support.hpp"
#include "vmc_fixture.hpp"

using namespace armtracker;
using namespace armtracker::stream;
using armtracker::assets::unityFromGltf;

namespace {

Eigen::Vector3d positionOf(const glm::mat4& m) { return unityFromGltf(glm::vec3(m[3])); }

Eigen::Quaterniond rotationOf(const glm::mat4& m) {
  return unityFromGltf(glm::normalize(glm::quat_cast(glm::mat3(m) / glm::length(glm::vec3(m[0])))));
}

Eigen::Quaterniond randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

}  // namespace

TEST_CASE("VMC: glTF to Unity (X negated) agrees with G to Unity through the engine's R_model_from_G") {
  std::mt19937 rng(3);  // fixed seed
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d v_G(n(rng), n(rng), n(rng));
    const Eigen::Quaterniond q_G = randomRotation(rng);
    // A vector and a rotation of G, mapped into glTF model space, then into Unity: as mapped
    // straight from G. 1e-6: float rounding of the glm path.
    CHECK((unityFromGltf(assets::modelFromG(v_G)) - unityFromG(v_G)).norm() < 1e-6);
    CHECK(test::angleDeg(unityFromGltf(assets::modelFromG(q_G)), unityFromG(q_G)) < 1e-4);
  }
  // The model's right hand, on glTF's −X, is on Unity's +X.
  CHECK(unityFromGltf(glm::vec3(-0.5f, 1.0f, 0.2f)).isApprox(Eigen::Vector3d(0.5, 1.0, 0.2), 1e-7));
}

TEST_CASE("VMC rig of a drawn model: at the T-pose, non-normalised bones are its nodes' rest local transforms in Unity axes") {
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    CAPTURE(side == ArmSide::kRight);
    const test::FittedRig fitted(test::rotatedBoneHumanoid(), test::fixtureGeometry(side));
    const VmcRig rig = assets::vmcRig(fitted.model, fitted.rig, fitted.retargeter);
    REQUIRE(rig.bones.size() == 4);
    CHECK(rig.side == side);
    CHECK(rig.description == fitted.model.name);
    const VmcArmPose pose = vmcArmPose(rig, VmcMode::kNonNormalised, Eigen::Quaterniond::Identity(), 0.0);
    REQUIRE(pose.count == 4);
    const auto chain = fitted.chain();
    for (std::size_t k = 0; k < 4; ++k) {
      CAPTURE(k);
      const assets::Transform& file = fitted.model.nodes[static_cast<std::size_t>(chain[k])].local;
      CHECK((pose.bones[k].position_unity_m - unityFromGltf(file.translation)).norm() < 1e-6);
      CHECK(test::angleDeg(pose.bones[k].rotation_unity, unityFromGltf(file.rotation)) < 1e-4);
    }
    // The fixture does what it is for: rest rotations far from the identity.
    CHECK(test::angleDeg(pose.bones[1].rotation_unity, Eigen::Quaterniond::Identity()) > 45.0);
    CHECK(vmcBoneName(pose.bones[0].bone, side) == (side == ArmSide::kRight ? "RightShoulder" : "LeftShoulder"));
  }
}

TEST_CASE("VMC rig of a drawn model: at the T-pose, normalised bones are identity rotations and the joints' offsets") {
  const test::FittedRig fitted(test::rotatedBoneHumanoid(), test::fixtureGeometry(ArmSide::kRight));
  const VmcRig rig = assets::vmcRig(fitted.model, fitted.rig, fitted.retargeter);
  const VmcArmPose pose = vmcArmPose(rig, VmcMode::kNormalised, Eigen::Quaterniond::Identity(), 0.0);
  REQUIRE(pose.count == 4);
  const auto global = fitted.model.globalTransforms(fitted.model.restPose());
  const auto chain = fitted.chain();
  const int chest = fitted.model.nodes[static_cast<std::size_t>(chain[0])].parent;
  for (std::size_t k = 0; k < 4; ++k) {
    CAPTURE(k);
    const int from = k == 0 ? chest : chain[k - 1];
    const Eigen::Vector3d offset = positionOf(global[static_cast<std::size_t>(chain[k])]) - positionOf(global[static_cast<std::size_t>(from)]);
    CHECK((pose.bones[k].position_unity_m - offset).norm() < 1e-6);
    CHECK(test::angleDeg(pose.bones[k].rotation_unity, Eigen::Quaterniond::Identity()) < 1e-6);
  }
  // The fixture's right arm in Unity: the clavicle 2 cm out and 12 cm up, then along +X.
  CHECK(pose.bones[0].position_unity_m.isApprox(Eigen::Vector3d(0.02, 0.12, 0.0), 1e-6));
  CHECK(pose.bones[2].position_unity_m.isApprox(Eigen::Vector3d(0.28, 0.0, 0.0), 1e-6));
  CHECK(pose.bones[3].position_unity_m.isApprox(Eigen::Vector3d(0.25, 0.0, 0.0), 1e-6));
}

TEST_CASE("VMC: both forms put the elbow and wrist where eqs. (5)-(6) do, non-normalised rotations are the drawn ones") {
  std::mt19937 rng(11);  // fixed seed
  std::uniform_real_distribution<double> flexion(0.0, 2.6);
  for (const float arm_down_deg : {0.0f, 45.0f}) {  // a T-pose and an A-pose model
    for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
      CAPTURE(arm_down_deg);
      CAPTURE(side == ArmSide::kRight);
      const ArmGeometry geometry = test::fixtureGeometry(side);
      const test::FittedRig fitted(test::rotatedBoneHumanoid(arm_down_deg), geometry);
      const VmcRig rig = assets::vmcRig(fitted.model, fitted.rig, fitted.retargeter);
      const auto rest = fitted.model.globalTransforms(fitted.retargeter.fittedRestPose());
      const auto chain = fitted.chain();
      const std::size_t chest = static_cast<std::size_t>(fitted.model.nodes[static_cast<std::size_t>(chain[0])].parent);
      const Eigen::Vector3d shoulder_unity = positionOf(rest[static_cast<std::size_t>(fitted.rig.upper_arm)]);
      for (int i = 0; i < 50; ++i) {
        const Eigen::Quaterniond q = randomRotation(rng);
        const double theta = flexion(rng);
        const ArmPose truth = armPose(q, theta, geometry);
        for (const VmcMode mode : {VmcMode::kNonNormalised, VmcMode::kNormalised}) {
          CAPTURE(vmcModeName(mode));
          const VmcArmPose pose = vmcArmPose(rig, mode, q, theta);
          // A receiver's chain from the chest (unmoved): at its drawn place and rotation, or
          // with the identity rotation of a normalised rig.
          Eigen::Vector3d at = positionOf(rest[chest]);
          Eigen::Quaterniond turn = mode == VmcMode::kNormalised ? Eigen::Quaterniond::Identity() : rotationOf(rest[chest]);
          std::array<Eigen::Vector3d, 4> joint;
          for (std::size_t k = 0; k < 4; ++k) {
            at += turn * pose.bones[k].position_unity_m;
            turn = turn * pose.bones[k].rotation_unity;
            joint[k] = at;
          }
          // 1e-5 m: the model's float transforms.
          CHECK((joint[1] - shoulder_unity).norm() < 1e-5);
          CHECK((joint[2] - (shoulder_unity + unityFromG(truth.elbow_world_m))).norm() < 1e-5);
          CHECK((joint[3] - (shoulder_unity + unityFromG(truth.wrist_world_m))).norm() < 1e-5);
        }
        const std::vector<assets::Transform> drawn = fitted.retargeter.pose(q, theta).local_pose;
        const VmcArmPose pose = vmcArmPose(rig, VmcMode::kNonNormalised, q, theta);
        for (std::size_t k = 0; k < 4; ++k) {
          CHECK(test::angleDeg(pose.bones[k].rotation_unity, unityFromGltf(drawn[static_cast<std::size_t>(chain[k])].rotation)) <
                1e-3);
        }
      }
    }
  }
}

TEST_CASE("VMC rig of human.glb: the bones are at its node translations, not the BVH skeleton's ~7 cm away") {
  const std::filesystem::path file = std::filesystem::path(ARMTRACKER_SOURCE_DIR) / "assets" / "models" / "human.glb";
  const ArmGeometry geometry;  // 0.30 m, 0.25 m: human.glb's own arm
  const test::FittedRig fitted(assets::loadGltf(file), geometry);
  const VmcRig rig = assets::vmcRig(fitted.model, fitted.rig, fitted.retargeter);
  const char* nodes[] = {"rightShoulder", "rightUpperArm", "rightLowerArm", "rightHand"};
  // human.glb's rest rotations are the identity in a T-pose (as VRM 0.x avatars'), so the two
  // forms send the same: the default mode serves VRM 0.x receivers too.
  for (const VmcMode mode : {VmcMode::kNonNormalised, VmcMode::kNormalised}) {
    const VmcArmPose pose = vmcArmPose(rig, mode, Eigen::Quaterniond::Identity(), 0.0);
    REQUIRE(pose.count == 4);
    for (std::size_t k = 0; k < 4; ++k) {
      CAPTURE(nodes[k]);
      const auto node = fitted.model.findNode(nodes[k]);
      REQUIRE(node);
      const glm::vec3 t = fitted.model.nodes[static_cast<std::size_t>(*node)].local.translation;
      CHECK((pose.bones[k].position_unity_m - Eigen::Vector3d(-t.x, t.y, t.z)).norm() < 1e-6);
      CHECK(test::angleDeg(pose.bones[k].rotation_unity, Eigen::Quaterniond::Identity()) < 1e-4);
    }
  }
  // What VMC sent before, the humanoid skeleton's clavicle, is elsewhere on the chest.
  const VmcRig skeleton = humanoidVmcRig(humanoidSkeleton(geometry));
  const double moved_m = (skeleton.bones[0].local_position_unity_m - rig.bones[0].local_position_unity_m).norm();
  MESSAGE("RightShoulder: the BVH skeleton's position is " << moved_m * 100.0 << " cm from human.glb's");
  CHECK(moved_m > 0.05);
}

TEST_CASE("VMC without a model: the humanoid skeleton's offsets and identity rest rotations, the same in both forms") {
  ArmGeometry geometry;
  geometry.side = ArmSide::kLeft;
  const HumanoidSkeleton skeleton = humanoidSkeleton(geometry);
  const VmcRig rig = humanoidVmcRig(skeleton);
  rig.validate();
  const int joints[] = {skeleton.shoulder, skeleton.upper_arm, skeleton.lower_arm, skeleton.hand};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.5, 0.8).normalized()));
  const VmcArmPose a = vmcArmPose(rig, VmcMode::kNonNormalised, q, 1.2);
  const VmcArmPose b = vmcArmPose(rig, VmcMode::kNormalised, q, 1.2);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(a.bones[k].position_unity_m.isApprox(unityFromG(skeleton.joints[static_cast<std::size_t>(joints[k])].offset_G_m)));
    CHECK(a.bones[k].position_unity_m.isApprox(b.bones[k].position_unity_m));
    CHECK(test::angleDeg(a.bones[k].rotation_unity, b.bones[k].rotation_unity) < 1e-9);
  }
  CHECK(test::angleDeg(b.bones[1].rotation_unity, unityFromG(q)) < 1e-9);
}

TEST_CASE("VMC rig: validate() names the bone and what is wrong") {
  VmcRig rig = humanoidVmcRig(humanoidSkeleton(ArmGeometry{}));
  std::swap(rig.bones[1], rig.bones[2]);
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("bones[1] is RightLowerArm, expected RightUpperArm"),
                       std::invalid_argument);
  rig = humanoidVmcRig(humanoidSkeleton(ArmGeometry{}));
  rig.bones[3].model_rotation_unity = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("bones[3]: a rotation is not a unit quaternion"), std::invalid_argument);
  rig.bones.pop_back();
  rig.bones.pop_back();
  CHECK_THROWS_WITH_AS(rig.validate(), doctest::Contains("2 bones, expected"), std::invalid_argument);
}

TEST_CASE("VMC: /VMC/Ext/OK carries loaded, calibration state, calibration mode and tracking status per stream status") {
  struct Row {
    StreamStatus status, last_sample;
    std::int32_t calibration_state, tracking_status;
  };
  const Row rows[] = {
      {StreamStatus::kNoData, StreamStatus::kNoData, 1, 0},              // waiting for the T-pose window
      {StreamStatus::kInitialising, StreamStatus::kInitialising, 2, 0},  // calibrating
      {StreamStatus::kTracking, StreamStatus::kTracking, 3, 1},          // calibrated, tracking
      {StreamStatus::kLinkLost, StreamStatus::kTracking, 3, 0},          // G holds, no tracking
      {StreamStatus::kLinkLost, StreamStatus::kInitialising, 2, 0},      // lost inside the window
      {StreamStatus::kLinkLost, StreamStatus::kNoData, 1, 0},            // nothing ever came
      {StreamStatus::kFailed, StreamStatus::kTracking, 0, 0},            // over: a new window to come
  };
  const VmcRig rig = humanoidVmcRig(humanoidSkeleton(ArmGeometry{}));
  const VmcArmPose pose = vmcArmPose(rig, VmcMode::kNonNormalised, Eigen::Quaterniond::Identity(), 0.0);
  for (const Row& row : rows) {
    CAPTURE(streamStatusName(row.status));
    CAPTURE(streamStatusName(row.last_sample));
    std::vector<std::uint8_t> out;
    appendVmcBundle(out, vmcAvailability(row.status, row.last_sample), 1.5, pose, rig.side);
    const auto messages = test::readOscBundle(out);
    REQUIRE(messages.size() == 7);
    CHECK(messages[0].address == "/VMC/Ext/OK");
    REQUIRE(messages[0].types == "iiii");
    CHECK(messages[0].i(0) == 1);
    CHECK(messages[0].i(1) == row.calibration_state);
    CHECK(messages[0].i(2) == 0);
    CHECK(messages[0].i(3) == row.tracking_status);
    CHECK(messages[1].address == "/VMC/Ext/T");
    CHECK(messages[1].f(0) == 1.5f);
  }
}

TEST_CASE("VMC rate: decimation by time holds the rate whatever the samples' rate and sends every sample at or above it") {
  std::mt19937 rng(5);  // fixed seed
  std::uniform_real_distribution<double> jitter_s(-0.002, 0.002);
  std::vector<double> at_100hz;  // 10 s of samples, ±2 ms of arrival jitter
  for (int k = 0; k < 1000; ++k) at_100hz.push_back(0.01 * k + jitter_s(rng));
  const auto sent = [](double rate_hz, const std::vector<double>& times) {
    VmcRateLimiter limiter(rate_hz);
    std::vector<double> out;
    for (const double t : times) {
      if (limiter.due(t)) out.push_back(t);
    }
    return out;
  };
  CHECK(sent(60.0, at_100hz).size() == doctest::Approx(600).epsilon(0.003));
  CHECK(sent(30.0, at_100hz).size() == doctest::Approx(300).epsilon(0.005));
  CHECK(sent(1.0, at_100hz).size() == doctest::Approx(10).epsilon(0.11));
  CHECK(sent(100.0, at_100hz).size() == 1000);  // the sample rate: every sample despite jitter
  CHECK(sent(250.0, at_100hz).size() == 1000);
  // At 60 Hz from 100 Hz the bundles are one or two samples apart, never three.
  const auto at_60 = sent(60.0, at_100hz);
  for (std::size_t i = 1; i < at_60.size(); ++i) CHECK(at_60[i] - at_60[i - 1] < 0.025);

  // The samples' rate changes (50 Hz, then 200 Hz): the bundles keep to 60 Hz where they can,
  // which no every-k-th-sample decimation does.
  std::vector<double> changing;
  for (int k = 0; k < 250; ++k) changing.push_back(0.02 * k);
  for (int k = 0; k < 1000; ++k) changing.push_back(5.0 + 0.005 * k);
  const auto at_changing = sent(60.0, changing);
  const auto before = std::count_if(at_changing.begin(), at_changing.end(), [](double t) { return t < 5.0; });
  CHECK(before == 250);  // 50 Hz < 60 Hz: every sample
  CHECK(static_cast<double>(at_changing.size() - static_cast<std::size_t>(before)) == doctest::Approx(300).epsilon(0.01));

  // After a 2 s gap the ticks restart: no burst of catch-up bundles.
  std::vector<double> gap;
  for (int k = 0; k < 100; ++k) gap.push_back(0.01 * k);
  for (int k = 0; k < 100; ++k) gap.push_back(3.0 + 0.01 * k);
  const auto at_gap = sent(60.0, gap);
  const auto after_gap = std::count_if(at_gap.begin(), at_gap.end(), [](double t) { return t >= 3.0 && t < 3.1; });
  CHECK(after_gap <= 7);  // 100 ms at 60 Hz
  CHECK(at_gap.size() == doctest::Approx(120).epsilon(0.02));

  for (const double bad : {0.0, -5.0, 1001.0, std::nan("")}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH_AS(VmcRateLimiter{bad}, doctest::Contains("expected more than 0 and at most 1000 bundles per second"),
                         std::invalid_argument);
  }
  CHECK_THROWS_WITH_AS(validateVmcRate(0.0), "'0' Hz, expected more than 0 and at most 1000 bundles per second",
                       std::invalid_argument);
}

TEST_CASE("PoseStreamer VMC: bundles at the rate on its clock, T since the first, status bundles without samples") {
  test::LoopbackReceiver pose_rx, vmc_rx;
  PoseStreamerParams params;
  params.pose = UdpDestination{"127.0.0.1", pose_rx.port()};
  params.vmc = UdpDestination{"127.0.0.1", vmc_rx.port()};
  params.vmc_rate_hz = 50.0;
  PoseStreamer streamer(params);
  const auto t0 = PoseStreamer::Clock::now();
  PoseFrame f;
  f.status = StreamStatus::kTracking;
  for (int i = 0; i < 100; ++i) {  // 1 s of 100 Hz samples
    f.t_s = 40.0 + 0.01 * i;        // the tracker's clock: not what VMC's T carries
    streamer.send(f, t0 + std::chrono::milliseconds(10 * i));
  }
  std::vector<float> times;
  while (true) {
    const auto bundle = vmc_rx.receive(200);
    if (bundle.empty()) break;
    const auto messages = test::readOscBundle(bundle);
    REQUIRE(messages.size() == 7);
    CHECK(messages[0].i(3) == 1);
    times.push_back(messages[1].f(0));
  }
  REQUIRE(times.size() == 50);
  for (std::size_t k = 0; k < times.size(); ++k) CHECK(times[k] == doctest::Approx(0.02 * static_cast<double>(k)).epsilon(1e-6));
  for (int i = 0; i < 100; ++i) CHECK(!pose_rx.receive(1000).empty());  // the pose datagram: every sample

  // The link is lost: a bundle that says so, with the last pose; no pose datagram.
  f.status = StreamStatus::kLinkLost;
  streamer.sendStatus(f, t0 + std::chrono::milliseconds(1250));
  const auto lost = test::readOscBundle(vmc_rx.receive(1000));
  REQUIRE(lost.size() == 7);
  CHECK(lost[0].i(1) == 3);  // calibrated: the last sample was tracking
  CHECK(lost[0].i(3) == 0);
  CHECK(lost[1].f(0) == doctest::Approx(1.25));
  CHECK(pose_rx.receive(100).empty());
  const PoseStreamerCounters c = streamer.counters();
  CHECK(c.frames == 100);
  CHECK(c.pose.datagrams_sent == 100);
  CHECK(c.vmc.datagrams_sent == 51);
}

TEST_CASE("PoseStreamer: a VMC rig for the other arm, or a bad rate, is refused naming the field") {
  PoseStreamerParams params;
  params.pose.reset();
  params.vmc.reset();
  ArmGeometry left;
  left.side = ArmSide::kLeft;
  params.vmc_rig = humanoidVmcRig(humanoidSkeleton(left));
  CHECK_THROWS_WITH_AS(PoseStreamer{params}, doctest::Contains("PoseStreamerParams.vmc_rig (humanoid skeleton) is for the other arm"),
                       std::invalid_argument);
  params.vmc_rig.reset();
  params.vmc_rate_hz = 0.0;
  CHECK_THROWS_WITH_AS(PoseStreamer{params}, doctest::Contains("VMC rate: '0' Hz"), std::invalid_argument);
}

TEST_CASE("VMC mode: the command line's two spellings and nothing else") {
  CHECK(parseVmcMode("non-normalised") == VmcMode::kNonNormalised);
  CHECK(parseVmcMode("normalised") == VmcMode::kNormalised);
  CHECK(!parseVmcMode("normalized"));
  CHECK(!parseVmcMode(""));
  CHECK(std::string(vmcModeName(VmcMode::kNonNormalised)) == "non-normalised");
}
