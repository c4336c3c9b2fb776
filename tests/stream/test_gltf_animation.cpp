// The glTF animation of a tracked recording: added to a skeleton .glb, 0 errors from the
// Khronos validator, re-read and its forward kinematics checked against the tracked arm.
#include <doctest/doctest.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "armtracker/animation/arm_animation.hpp"
#include "armtracker/animation/gltf_animation.hpp"
#include "armtracker/export/arm_keyframes.hpp"
#include "armtracker/kinematics/humanoid_skeleton.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "glb_arm_check.hpp"
#include "support/run_command.hpp"

using namespace armtracker;
namespace fs = std::filesystem;

namespace {

// VRM 1.0's bone name from Unity's: lower-case first letter ("RightUpperArm" → "rightUpperArm").
std::string vrmName(std::string_view unity) {
  std::string s(unity);
  s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

// A rig without a mesh: the humanoid skeleton's joints as nodes, T-pose at rest, glTF axes.
std::vector<std::uint8_t> skeletonGlb(const HumanoidSkeleton& s) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const HumanoidJoint& j : s.joints) {
    const Eigen::Vector3d t = exports::yUpFromG(j.offset_G_m);
    nodes.push_back({{"name", vrmName(j.unity_bone)}, {"translation", {t.x(), t.y(), t.z()}}});
  }
  for (std::size_t k = 0; k < s.joints.size(); ++k) {
    if (s.joints[k].parent >= 0) nodes[static_cast<std::size_t>(s.joints[k].parent)]["children"].push_back(k);
  }
  const nlohmann::json gltf = {{"asset", {{"version", "2.0"}, {"generator", "armtracker stream_tests"}}},
                               {"scene", 0},
                               {"scenes", {{{"nodes", {0}}}}},
                               {"nodes", nodes}};
  return animation::joinGlb(gltf.dump(), {});
}

}  // namespace

TEST_CASE("glTF animation: validator reports 0 errors, re-read keys reproduce the tracked wrist") {
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kHandToMouth;
  spec.duration_s = 8.0;
  spec.seed = 6;
  ArmTrackingParams params;
  const ArmRecording rec = sim::toRecording(
      sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{}, params.geometry, spec.duration_s, spec.seed));
  const ArmTrack track = trackRecording(rec, params);
  const exports::ArmKeyframes keys = exports::resampleArmTrack(track, exports::medianSampleInterval_s(track));
  REQUIRE(keys.t_s.size() == track.t_s.size());

  const HumanoidSkeleton skeleton = humanoidSkeleton(params.geometry);
  const auto channels = animation::armRotationChannels(keys, ArmSide::kRight, "rightUpperArm", "rightLowerArm");
  const std::vector<std::uint8_t> glb =
      animation::addRotationAnimation(skeletonGlb(skeleton), "skeleton.glb", "recording", keys.t_s, channels);

  const fs::path file = fs::path(ARMTRACKER_BINARY_DIR) / "stream_test_files" / "animated_skeleton.glb";
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(glb.data()), static_cast<std::streamsize>(glb.size()));

  if (test::runCommand("command -v node").status != 0) {
    MESSAGE("skipped the validator: node is not installed (.ci/install-deps installs nodejs and gltf-validator)");
  } else {
    const auto run = test::validateGltf(file.string());
    if (run.status == 3) {
      MESSAGE("skipped the validator: " << run.output);
    } else {
      REQUIRE_MESSAGE(run.status == 0, run.output);
      MESSAGE("Khronos validator: " << run.output);
      CHECK(run.output.rfind("errors 0 ", 0) == 0);
    }
  }

  // Re-read: the keys and the file's own node offsets, by forward kinematics.
  const test::GlbArmKeys reread = test::readGlbArmAnimation(glb, "rightUpperArm", "rightLowerArm", "rightHand");
  REQUIRE(reread.t_s.size() == keys.t_s.size());
  double max_error_m = 0.0;
  for (std::size_t k = 0; k < keys.t_s.size(); ++k) {
    CHECK(reread.t_s[k] == static_cast<double>(static_cast<float>(keys.t_s[k] - keys.t_s[0])));
    max_error_m = std::max(max_error_m, (reread.wrist_G_m[k] - track.wrist_G_m[k]).norm());
  }
  MESSAGE("glTF keys vs tracked wrist: max error " << max_error_m * 1e6 << " um");
  CHECK(max_error_m < 1e-5);  // float32 quaternions: ~1e-7 relative on a 0.55 m arm
}

TEST_CASE("glTF animation: bad input names the file and what was expected") {
  const HumanoidSkeleton skeleton = humanoidSkeleton(ArmGeometry{});
  const std::vector<std::uint8_t> glb = skeletonGlb(skeleton);
  const std::vector<double> times = {0.0, 0.1};
  std::vector<animation::RotationChannel> channels(1);
  channels[0].node_name = "rightUpperArm";
  channels[0].rotations = {Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};
  const auto error = [&](std::span<const std::uint8_t> bytes, std::span<const double> t,
                         std::span<const animation::RotationChannel> c) {
    try {
      animation::addRotationAnimation(bytes, "x.glb", "recording", t, c);
    } catch (const animation::GltfAnimationError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::vector<std::uint8_t> bad = glb;
  bad[0] = 'X';
  CHECK(error(bad, times, channels) == "x.glb: no 'glTF' magic, expected a binary glTF (.glb)");
  bad = glb;
  bad.pop_back();
  CHECK(error(bad, times, channels).find("header length") != std::string::npos);
  auto missing = channels;
  missing[0].node_name = "tail";
  CHECK(error(glb, times, missing) == "x.glb: no node named 'tail'");
  const std::vector<double> backwards = {0.1, 0.1};
  CHECK(error(glb, backwards, channels) == "x.glb: key time 1 = 0.100000 s, expected finite and increasing");
  auto short_channel = channels;
  short_channel[0].rotations.pop_back();
  CHECK(error(glb, times, short_channel) ==
        "x.glb: channel 'rightUpperArm' has 1 rotations, expected 2 (one per key time)");
}
