#include "armtracker/model/human_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "armtracker/model/body_shape.hpp"
#include "armtracker/model/mesh_decimation.hpp"
#include "armtracker/model/skeleton.hpp"
#include "armtracker/model/skin_weights.hpp"
#include "armtracker/model/surface_nets.hpp"

namespace armtracker::model {

namespace {

constexpr int kNewtonSteps = 4;  // the projection converges to < 0.1 mm in 2-3 steps

// Skin-weight falloff per joint, as a fraction of height x girth (skin_weights.hpp). Linear
// blend skinning folds the inside of a bend where the weights change over a short stretch, so
// the joints that bend furthest blend widest: the shoulder girdle (upper chest, shoulders,
// upper arms: elevation through 180°) over 0.07 (12 cm at 1.75 m, average), the elbow
// (flexion to 150°) over 0.05; the rest over 0.02. Narrower shoulder or elbow blends turn
// faces over in the deformation tests (tests/model/test_deformation.cpp).
std::vector<double> weightFalloffs(const BodyProportions& body) {
  // Blends scale with the flesh they cross: height times the build's girth.
  const double scale_m = body.height_m * body.girth_scale;
  std::vector<double> falloff_m(kJointCount, 0.02 * scale_m);
  for (Joint j : {Joint::kUpperChest, Joint::kLeftShoulder, Joint::kRightShoulder, Joint::kLeftUpperArm,
                  Joint::kRightUpperArm}) {
    falloff_m[static_cast<int>(j)] = 0.07 * scale_m;
  }
  for (Joint j : {Joint::kLeftLowerArm, Joint::kRightLowerArm}) falloff_m[static_cast<int>(j)] = 0.05 * scale_m;
  return falloff_m;
}

// Fewer triangles where the surface is flat or bends one way only (mesh_decimation.hpp), within
// 2 mm of the polygonised surface on a 1.75 m figure: two-thirds of a pixel when the figure
// fills a 720-pixel view, and the shading, from the surface's own normals, does not change.
// Skinning sets the rest: where a joint that bends far blends its bones (a wide falloff,
// below), vertices with no weight above kRigidWeight stay, and no edge may join vertices whose
// weights differ by more than kMaxWeightStep (L1) — a long edge across a blend folds in the
// bend. Tighter than the deformation tests need (tests/model/test_deformation.cpp): with a
// lock at 0.98 the elbow keeps 0.360 of its volume against the test's 0.36.
constexpr double kSimplifyErrorPerHeight = 0.002 / 1.75;
constexpr double kSimplifyEdgePerHeight = 0.06 / 1.75;
constexpr float kRigidWeight = 0.995f;
constexpr float kMaxWeightStep = 0.5f;

// The surface with each vertex's skin influences (skin_weights.hpp).
struct SkinnedSurface {
  TriangleMesh mesh;
  std::vector<VertexInfluences> influences;
};

SkinnedSurface simplified(const TriangleMesh& surface, const BodyShape& shape, const std::vector<double>& falloff_m,
                          double height_m) {
  std::vector<VertexInfluences> influences(surface.positions_m.size());
  std::vector<std::array<float, kJointCount>> weights(surface.positions_m.size());
  std::vector<bool> locked(weights.size());
  const double narrowest_m = *std::min_element(falloff_m.begin(), falloff_m.end());
  for (std::size_t v = 0; v < weights.size(); ++v) {
    const VertexInfluences& inf = influences[v] = skinInfluences(shape.jointDistances(surface.positions_m[v]), falloff_m);
    weights[v].fill(0.0f);
    bool wide_blend = false;
    for (int s = 0; s < 4; ++s) {
      weights[v][inf.joint[s]] += inf.weight[s];
      wide_blend = wide_blend || (inf.weight[s] > 0.0f && falloff_m[inf.joint[s]] > narrowest_m);
    }
    locked[v] = wide_blend && inf.weight[0] < kRigidWeight;
  }
  DecimationParams params;
  params.max_error_m = kSimplifyErrorPerHeight * height_m;
  params.max_edge_m = kSimplifyEdgePerHeight * height_m;
  params.may_remove = [&](std::uint32_t v) { return !locked[v]; };
  params.may_join = [&](std::uint32_t a, std::uint32_t b) {
    float step = 0.0f;
    for (int j = 0; j < kJointCount; ++j) step += std::abs(weights[a][j] - weights[b][j]);
    return step <= kMaxWeightStep;
  };
  DecimatedMesh decimated = decimate(surface, params);
  SkinnedSurface out{std::move(decimated.mesh), {}};
  out.influences.reserve(decimated.source_vertex.size());
  for (std::uint32_t v : decimated.source_vertex) out.influences.push_back(influences[v]);
  return out;
}

std::string shortest(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// Sample grid covering the shape's bounds with two cells of margin all round.
SampleGrid gridFor(const BodyShape& shape, double step_m) {
  const glm::dvec3 lo = shape.min_m - glm::dvec3(2.0 * step_m);
  const glm::dvec3 hi = shape.max_m + glm::dvec3(2.0 * step_m);
  SampleGrid grid;
  grid.origin_m = lo;
  grid.step_m = step_m;
  grid.samples = glm::ivec3(glm::ceil((hi - lo) / step_m)) + 1;
  return grid;
}

assets::Material material(const char* name, glm::vec4 base_color_linear) {
  assets::Material m;
  m.name = name;
  m.base_color_factor = base_color_linear;
  m.metallic_factor = 0.0f;   // skin and fabric are dielectrics
  m.roughness_factor = 0.6f;  // a soft sheen, not a mirror
  return m;
}

}  // namespace

std::string makeModelCommand(const HumanParams& params) {
  std::string command = "armtracker make-model --height " + shortest(params.height_m);
  if (params.upper_arm_m) command += " --upper-arm " + shortest(*params.upper_arm_m);
  if (params.forearm_m) command += " --forearm " + shortest(*params.forearm_m);
  return command + " --build " + std::string(buildName(params.build));
}

assets::Model makeHumanModel(const HumanParams& params) {
  const BodyProportions body = resolveProportions(params);
  const Skeleton skeleton = buildSkeleton(body);
  const BodyShape shape = buildBodyShape(body, skeleton);
  const std::vector<double> falloff_m = weightFalloffs(body);
  SkinnedSurface skinned = simplified(
      polygonise([&](const glm::dvec3& p) { return shape.field(p); }, gridFor(shape, kGridStepPerHeight * body.height_m),
                 kNewtonSteps),
      shape, falloff_m, body.height_m);
  const TriangleMesh& surface = skinned.mesh;

  assets::Model model;
  model.name = "armtracker human";
  // Nodes: the mesh node, then the joints (node = joint + 1).
  assets::Node mesh_node;
  mesh_node.name = "human";
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  model.nodes.push_back(mesh_node);
  assets::Skin skin;
  skin.name = "humanoid";
  skin.skeleton = 1;
  for (int j = 0; j < kJointCount; ++j) {
    assets::Node node;
    node.name = std::string(jointName(static_cast<Joint>(j)));
    node.parent = j == 0 ? -1 : static_cast<int>(jointParent(static_cast<Joint>(j))) + 1;
    node.local.translation = glm::vec3(skeleton.local_offset_m[j]);
    model.nodes.push_back(node);
    if (node.parent >= 0) model.nodes[node.parent].children.push_back(j + 1);
    skin.joints.push_back(j + 1);
  }
  // Inverse bind matrices from the float node transforms that the file will hold, so that the
  // bind pose reproduces the mesh exactly: joint_from_model = translate(−model_from_joint).
  const std::vector<glm::mat4> bind = model.globalTransforms(model.restPose());
  for (int j = 0; j < kJointCount; ++j) {
    glm::mat4 joint_from_model(1.0f);
    joint_from_model[3] = glm::vec4(-glm::vec3(bind[j + 1][3]), 1.0f);
    skin.inverse_bind_matrices.push_back(joint_from_model);
  }
  model.skins.push_back(skin);
  model.scene_roots = {0, 1};

  // One primitive, one material: which arm is highlighted is the renderer's choice at run
  // time (view/arm_view.hpp), by the skin weights, so the file holds no tracked side.
  assets::Mesh mesh;
  mesh.name = "human";
  assets::Primitive& prim = mesh.primitives.emplace_back();
  prim.material = 0;
  for (std::size_t v = 0; v < surface.positions_m.size(); ++v) {
    prim.positions.push_back(glm::vec3(surface.positions_m[v]));
    prim.normals.push_back(glm::normalize(glm::vec3(shape.normal(surface.positions_m[v]))));
    const VertexInfluences& inf = skinned.influences[v];
    prim.joints0.push_back(glm::u16vec4(inf.joint[0], inf.joint[1], inf.joint[2], inf.joint[3]));
    prim.weights0.push_back(glm::vec4(inf.weight[0], inf.weight[1], inf.weight[2], inf.weight[3]));
  }
  for (const auto& tri : surface.triangles) prim.indices.insert(prim.indices.end(), tri.begin(), tri.end());
  model.meshes.push_back(mesh);
  // Linear base colour: a light neutral skin, against which the renderer's orange highlight of
  // the tracked arm reads at a glance.
  model.materials.push_back(material("skin", {0.62f, 0.50f, 0.43f, 1.0f}));
  return model;
}

}  // namespace armtracker::model
