#pragma once
// The generated human as an assets::Model, ready for the glTF writer and the renderer.
//
// Layout (what the loader and retargeter can rely on):
//   node 0 "human": the skinned mesh (mesh 0, skin 0), a scene root with no transform;
//   nodes 1..22: the joints in Joint order (node = joint + 1), VRM humanoid names, rest
//     rotations identity (skeleton.hpp); skin 0 lists them in that order, so a JOINTS_0 value
//     is the Joint enum value; skin.skeleton = hips.
//   mesh 0: one primitive, the closed surface, material 0 "skin". Neither arm has a colour
//     of its own: the renderer highlights the tracked arm, either side, by its skin weights
//     (view/arm_view.hpp).
#include <string>

#include "armtracker/assets/model.hpp"
#include "armtracker/model/proportions.hpp"

namespace armtracker::model {

// Polygonisation step as a fraction of height: 1/135 (13 mm at 1.75 m) resolves the hand's
// 2.1 cm thickness with two cells: 24-35k triangles for every build and arm length (the same
// at any height: every length scales with H), which simplification (human_model.cpp) then
// brings down by about a third.
inline constexpr double kGridStepPerHeight = 1.0 / 135.0;

// Throws std::invalid_argument (from HumanParams::validate) for bad params.
assets::Model makeHumanModel(const HumanParams& params);

// "armtracker make-model --height 1.75 --upper-arm 0.3 --forearm 0.25 --build average": the
// command that regenerates this model, stored as the file's asset.generator.
std::string makeModelCommand(const HumanParams& params);

}  // namespace armtracker::model
