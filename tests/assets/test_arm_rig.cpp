// Rig discovery: every naming convention on both sides, the hierarchy fallback (T-pose,
// A-pose, with a clavicle, under a Z-up root), the sample models, overrides, and the failure message.
#include <doctest/doctest.h>

#include "armtracker/assets/arm_rig.hpp"
#include "armtracker/assets/asset_error.hpp"
#include "armtracker/assets/gltf_loader.hpp"
#include "gltf_fixture.hpp"
#include "rig_fixture.hpp"

using namespace armtracker;
using test::HumanoidNodes;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string rigError(const assets::Model& model, ArmSide side, const assets::RigOverrides& overrides = {}) {
  try {
    (void)assets::findArmRig(model, side, overrides);
  } catch (const assets::AssetError& e) {
    return e.what();
  }
  return "";
}

void checkFinds(const assets::Model& model, const char* found_by, bool with_clavicle) {
  for (int s = 0; s < 2; ++s) {
    const ArmSide side = s == 0 ? ArmSide::kRight : ArmSide::kLeft;
    CAPTURE(s);
    const assets::ArmRig rig = assets::findArmRig(model, side);
    CHECK(rig.side == side);
    CHECK(rig.upper_arm == HumanoidNodes::kUpperArm[s]);
    CHECK(rig.lower_arm == HumanoidNodes::kLowerArm[s]);
    CHECK(rig.hand == HumanoidNodes::kHand[s]);
    if (with_clavicle) {
      CHECK(rig.shoulder == HumanoidNodes::kClavicle[s]);
    } else {
      CHECK_FALSE(rig.shoulder.has_value());
    }
    CHECK(rig.found_by == found_by);
  }
}

}  // namespace

TEST_CASE("arm rig: found by name in every convention, both sides") {
  const test::RigNames conventions[] = {
      test::kVrmNames,
      {"Mixamo", "Right", "Left", "mixamorig:%Shoulder", "mixamorig:%Arm", "mixamorig:%ForeArm", "mixamorig:%Hand", "mixamorig:%HandIndex1"},
      {"Mixamo without namespace", "Right", "Left", "mixamorig_%Shoulder", "mixamorig_%Arm", "mixamorig_%ForeArm", "mixamorig_%Hand", "mixamorig_%HandIndex1"},
      {"Rigify", "R", "L", "shoulder.%", "upper_arm.%", "forearm.%", "hand.%", "f_index.01.%"},
      {"Rigify deform", "R", "L", "DEF-shoulder.%", "DEF-upper_arm.%", "DEF-forearm.%", "DEF-hand.%", "DEF-f_index.01.%"},
      {"Blender duplicates", "R", "L", "shoulder.%.001", "upper_arm.%.001", "forearm.%.001", "hand.%.001", "finger.%.001"},
      {"Blender underscore", "R", "L", "shoulder_%", "upper_arm_%", "forearm_%", "hand_%", "finger_%"},
      {"Unity HumanBodyBones", "Right", "Left", "%Shoulder", "%UpperArm", "%LowerArm", "%Hand", "%IndexProximal"},
      {"Unreal", "r", "l", "clavicle_%", "upperarm_%", "lowerarm_%", "hand_%", "index_01_%"},
      {"plain prefix", "r", "l", "%_clavicle", "%_upperarm", "%_forearm", "%_hand", "%_finger"},
      {"plain suffix", "R", "L", "Clavicle_%", "UpperArm_%", "ForeArm_%", "Hand_%", "Finger_%"},
      {"all lower case", "right", "left", "%shoulder", "%upperarm", "%forearm", "%hand", "%finger"},
      {"VRoid", "R", "L", "J_Bip_%_Shoulder", "J_Bip_%_UpperArm", "J_Bip_%_LowerArm", "J_Bip_%_Hand", "J_Bip_%_Index1"},
      {"3ds Max biped", "R", "L", "Bip01 % Clavicle", "Bip01 % UpperArm", "Bip01 % Forearm", "Bip01 % Hand", "Bip01 % Finger0"},
      {"SMPL", "R", "L", "%_Collar", "%_Shoulder", "%_Elbow", "%_Wrist", "%_Hand"},
  };
  for (const test::RigNames& names : conventions) {
    CAPTURE(std::string(names.convention));
    checkFinds(test::humanoid(names), "names", true);
  }
}

TEST_CASE("arm rig: unnamed rigs by hierarchy and geometry (T-pose, A-pose, Z-up root in centimetres)") {
  checkFinds(test::humanoid(test::kUnnamed), "hierarchy", true);
  checkFinds(test::humanoid(test::kUnnamed, 45.0f), "hierarchy", true);
  assets::Transform z_up;
  z_up.rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
  z_up.scale = glm::vec3(0.01f);
  checkFinds(test::humanoid(test::kUnnamed, 0.0f, z_up), "hierarchy", true);

  // Without a clavicle (upper arms hung on the chest, the clavicle node a leafless helper) the
  // chain of 4 is upper arm, lower arm, hand, finger: its first segment is the longest.
  assets::Model no_clavicle = test::humanoid(test::kUnnamed);
  for (int s = 0; s < 2; ++s) {
    auto& clavicle = no_clavicle.nodes[static_cast<std::size_t>(HumanoidNodes::kClavicle[s])];
    auto& upper = no_clavicle.nodes[static_cast<std::size_t>(HumanoidNodes::kUpperArm[s])];
    upper.local.translation += clavicle.local.translation;
    upper.parent = 3;  // chest
    no_clavicle.nodes[3].children.push_back(HumanoidNodes::kUpperArm[s]);
    clavicle.children.clear();
  }
  for (int s = 0; s < 2; ++s) {
    const assets::ArmRig rig = assets::findArmRig(no_clavicle, s == 0 ? ArmSide::kRight : ArmSide::kLeft);
    CHECK(rig.upper_arm == HumanoidNodes::kUpperArm[s]);
    CHECK(rig.lower_arm == HumanoidNodes::kLowerArm[s]);
    CHECK(rig.hand == HumanoidNodes::kHand[s]);
    CHECK_FALSE(rig.shoulder.has_value());
  }
}

TEST_CASE("arm rig: the sample models' unnamed arms by hierarchy") {
  struct Expected {
    std::string model;
    const char* right[3];
    const char* left[3];
  };
  const Expected samples[] = {
      {"RiggedFigure", {"arm_joint_R_1", "arm_joint_R_2", "arm_joint_R_3"}, {"arm_joint_L_1", "arm_joint_L_2", "arm_joint_L_3"}},
      {"CesiumMan",
       {"Skeleton_arm_joint_R", "Skeleton_arm_joint_R__2_", "Skeleton_arm_joint_R__3_"},
       {"Skeleton_arm_joint_L__4_", "Skeleton_arm_joint_L__3_", "Skeleton_arm_joint_L__2_"}},
  };
  for (const Expected& e : samples) {
    CAPTURE(e.model);
    const auto path = test::sampleModel(e.model);
    if (path.empty()) {
      MESSAGE("skipped: no " << e.model << " at " << ARMTRACKER_SHARED_DIR << "/data/models");
      continue;
    }
    const assets::Model model = assets::loadGltf(path);
    for (int s = 0; s < 2; ++s) {
      const assets::ArmRig rig = assets::findArmRig(model, s == 0 ? ArmSide::kRight : ArmSide::kLeft);
      const char* const* names = s == 0 ? e.right : e.left;
      CHECK(model.nodes[static_cast<std::size_t>(rig.upper_arm)].name == names[0]);
      CHECK(model.nodes[static_cast<std::size_t>(rig.lower_arm)].name == names[1]);
      CHECK(model.nodes[static_cast<std::size_t>(rig.hand)].name == names[2]);
      CHECK_FALSE(rig.shoulder.has_value());
      CHECK(rig.found_by == "hierarchy");
    }
  }
}

TEST_CASE("arm rig: the tracked arm's nodes are its upper arm and all below it, on that side only") {
  const assets::Model model = test::humanoid(test::kVrmNames);
  for (int s = 0; s < 2; ++s) {
    CAPTURE(s);
    const assets::ArmRig rig = assets::findArmRig(model, s == 0 ? ArmSide::kRight : ArmSide::kLeft);
    const std::vector<bool> tracked = assets::trackedArmNodes(model, rig);
    REQUIRE(tracked.size() == model.nodes.size());
    // humanoid(): upper arm, lower arm, hand, then the finger, in consecutive nodes.
    const int finger = HumanoidNodes::kHand[s] + 1;
    REQUIRE(model.nodes[static_cast<std::size_t>(finger)].parent == HumanoidNodes::kHand[s]);
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
      CAPTURE(model.nodes[n].name);
      const bool arm = static_cast<int>(n) >= HumanoidNodes::kUpperArm[s] && static_cast<int>(n) <= finger;
      CHECK(tracked[n] == arm);  // not the clavicle, the other arm, the head or the legs
    }
  }
}

TEST_CASE("arm rig: overrides from a file or a struct replace discovery") {
  const assets::Model model = test::humanoid(test::kUnnamed);
  const assets::RigOverrides parsed = assets::parseRigOverrides(
      "# my rig\nupper_arm = bone_L_2\nlower_arm = bone_L_3   # elbow\nhand = bone_L_4\nshoulder = bone_L_1\n", "rig.txt");
  // Deliberately the left arm's joints for the right side: the override wins over geometry.
  const assets::ArmRig rig = assets::findArmRig(model, ArmSide::kRight, parsed);
  CHECK(rig.upper_arm == HumanoidNodes::kUpperArm[1]);
  CHECK(rig.lower_arm == HumanoidNodes::kLowerArm[1]);
  CHECK(rig.hand == HumanoidNodes::kHand[1]);
  CHECK(rig.shoulder == HumanoidNodes::kClavicle[1]);
  CHECK(rig.found_by == "override");

  assets::RigOverrides upper_only;
  upper_only.upper_arm = "bone_R_2";  // lower arm and hand follow down the main branch
  const assets::ArmRig derived = assets::findArmRig(model, ArmSide::kRight, upper_only);
  CHECK(derived.lower_arm == HumanoidNodes::kLowerArm[0]);
  CHECK(derived.hand == HumanoidNodes::kHand[0]);

  assets::RigOverrides typo;
  typo.upper_arm = "bone_R_9";
  const std::string message = rigError(model, ArmSide::kRight, typo);
  CHECK_MESSAGE(contains(message, "humanoid unnamed: rig override upper_arm = 'bone_R_9': no node has that name (nodes: root, hips"), message);

  assets::RigOverrides reversed;
  reversed.upper_arm = "bone_R_4";
  reversed.lower_arm = "bone_R_3";
  reversed.hand = "bone_R_2";
  CHECK(contains(rigError(model, ArmSide::kRight, reversed), "upper arm 'bone_R_4' is not an ancestor of lower arm 'bone_R_3'"));

  CHECK_THROWS_WITH(assets::parseRigOverrides("elbow = x\n", "rig.txt"),
                    "rig.txt:1: unknown key 'elbow', expected shoulder, upper_arm, lower_arm or hand");
  CHECK_THROWS_WITH(assets::parseRigOverrides("\nhand =\n", "rig.txt"), "rig.txt:2: hand needs a node name");
}

TEST_CASE("arm rig: a body without arms fails with what each method found") {
  assets::Model model = test::humanoid(test::kVrmNames);
  // Cut both arms off at the clavicle and rename the right hand: names find only a partial chain.
  for (int s = 0; s < 2; ++s) {
    const int clavicle = HumanoidNodes::kClavicle[s];
    auto& chest_children = model.nodes[3].children;
    chest_children.erase(std::remove(chest_children.begin(), chest_children.end(), clavicle), chest_children.end());
    model.nodes[static_cast<std::size_t>(clavicle)].parent = -1;
    model.nodes[static_cast<std::size_t>(clavicle)].local.translation.x += s == 0 ? 5.0f : -5.0f;  // far away, a root
  }
  model.nodes[static_cast<std::size_t>(HumanoidNodes::kHand[0])].name = "gripper";
  const std::string message = rigError(model, ArmSide::kRight);
  CHECK_MESSAGE(contains(message, "humanoid VRM: no right arm found. By name: clavicle none, shoulder 'rightShoulder', upper arm "
                                  "'rightUpperArm', lower arm 'rightLowerArm', hand none. By hierarchy: looked at "),
                message);
  CHECK_MESSAGE(contains(message, "chain(s) of >= 3 joints leaving the torso toward -X. Name the joints in a rig override"), message);
}
