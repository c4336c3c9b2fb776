#pragma once
// Finding one arm's joints in a model: shoulder (clavicle, optional), upper arm, lower arm
// (forearm) and hand. Three ways, in this order of precedence:
//   1. overrides: node names given by the user (a struct, or `upper_arm = NAME` lines);
//   2. names, case-insensitive, after dropping any namespace prefix (`mixamorig:`, `Armature|`)
//      and Blender's duplicate suffix (`.001`):
//      VRM `rightUpperArm`, Mixamo `RightArm`/`RightForeArm`/`RightHand`/`RightShoulder`,
//      Blender/Rigify `upper_arm.R`/`forearm.R`/`hand.R`/`shoulder.R` (and `DEF-` bones),
//      Unity HumanBodyBones `RightUpperArm`/`RightLowerArm`, Unreal `upperarm_r`/`lowerarm_r`/
//      `clavicle_r`, VRoid `J_Bip_R_UpperArm`, 3ds Max `Bip01 R Forearm`, plain `r_upperarm`,
//      `UpperArm_R`, SMPL `R_Collar`/`R_Shoulder`/`R_Elbow`/`R_Wrist`; the side is a token
//      `right`/`r`/`left`/`l` anywhere in the name (split at `_ . - space` and camelCase);
//   3. hierarchy and geometry, for unnamed rigs: a chain of ≥ 3 joints that branches off a
//      parent on the body's centre line (a parent with several children: neck, arms), starts
//      above mid-height and ends well out on the arm's side (right = −X, glTF §3.4 with the
//      character facing +Z), the longest such chain winning; in a chain of 4 a first segment
//      under 3/4 of the next two is the clavicle.
// The chain must be upper arm → … → lower arm → … → hand (ancestors in that order).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armtracker/assets/model.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"

namespace armtracker::assets {

struct ArmRig {
  ArmSide side = ArmSide::kRight;
  std::optional<int> shoulder;  // clavicle node, if the rig has one (it stays at bind)
  int upper_arm = -1;           // node whose origin is the shoulder joint centre
  int lower_arm = -1;           // node whose origin is the elbow joint centre
  int hand = -1;                // node whose origin is the wrist joint centre
  std::string found_by;         // "override", "names" or "hierarchy": for logs and the UI
};

// Node names that replace discovery; empty = discover. Given upper_arm/lower_arm/hand fix the
// chain (a missing one is its overridden neighbour's parent or child on the longest branch).
struct RigOverrides {
  std::string shoulder;
  std::string upper_arm;
  std::string lower_arm;
  std::string hand;
};

// `shoulder = NAME`, `upper_arm = NAME`, `lower_arm = NAME`, `hand = NAME` lines, '#'
// comments (io/key_value.hpp). Throws std::runtime_error "DISPLAY:LINE: problem".
RigOverrides parseRigOverrides(std::string_view text, std::string_view display_name);

// Throws AssetError when no arm is found, listing what each method found, or when an override
// names no node or the chain's order is wrong.
ArmRig findArmRig(const Model& model, ArmSide side, const RigOverrides& overrides = {});

// Per node of `model`: whether it moves with the tracked arm, i.e. it is the rig's upper arm or
// lies below it (forearm, hand, fingers, twist helpers). The clavicle is not part of it: it
// stays at bind. What the renderer highlights (view/arm_view.hpp).
std::vector<bool> trackedArmNodes(const Model& model, const ArmRig& rig);

}  // namespace armtracker::assets
