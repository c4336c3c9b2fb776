#include "armtracker/view/arm_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "armtracker/assets/gltf_loader.hpp"
#include "armtracker/assets/retarget.hpp"
#include "armtracker/assets/skinning.hpp"
#include "armtracker/assets/tracker_frame.hpp"
#include "armtracker/conventions.hpp"

#ifndef ARMTRACKER_SOURCE_ASSET_DIR
#error "ARMTRACKER_SOURCE_ASSET_DIR must name the source tree's assets/ directory"
#endif

namespace armtracker::view {

std::filesystem::path defaultModelPath() {
  if (const char* file = std::getenv("ARMTRACKER_MODEL"); file && *file) return file;
  const std::filesystem::path source = std::filesystem::path(ARMTRACKER_SOURCE_ASSET_DIR) / "models" / "human.glb";
  std::error_code error;
  if (std::filesystem::is_regular_file(source, error)) return source;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return (error ? std::filesystem::path(".") : exe.parent_path().parent_path()) / "assets" / "models" / "human.glb";
}

ArmView::ArmView(const std::filesystem::path& model_file, const ArmGeometry& geometry, const assets::RigOverrides& overrides)
    : ArmView(assets::loadGltf(model_file), geometry, overrides) {}

ArmView::ArmView(assets::Model model, const ArmGeometry& geometry, const assets::RigOverrides& overrides)
    : model_(std::move(model)), geometry_(geometry) {
  rig_ = assets::findArmRig(model_, geometry_.side, overrides);
  const std::vector<bool> tracked = assets::trackedArmNodes(model_, rig_);
  for (const assets::Skin& skin : model_.skins) {
    auto& highlight = joint_highlight_.emplace_back();
    for (int node : skin.joints) highlight.push_back(tracked[static_cast<std::size_t>(node)] ? 1.0f : 0.0f);
  }
  retargeter_ = std::make_unique<assets::ArmRetargeter>(model_, rig_, geometry_);
  gpu_model_ = std::make_unique<gfx::GpuModel>(model_);
  // The floor and the figure's height from the rest pose's skinned vertices.
  const auto globals = model_.globalTransforms(retargeter_->fittedRestPose());
  float min_y = std::numeric_limits<float>::max(), max_y = std::numeric_limits<float>::lowest();
  for (std::size_t n = 0; n < model_.nodes.size(); ++n) {
    const auto& node = model_.nodes[n];
    if (node.mesh < 0) continue;
    for (const auto& primitive : model_.meshes[node.mesh].primitives) {
      std::vector<glm::vec3> positions;
      if (node.skin >= 0 && !primitive.joints0.empty()) {
        positions = assets::skinPrimitive(primitive, assets::jointMatrices(model_, node.skin, globals)).positions;
      } else {
        for (const auto& p : primitive.positions) positions.push_back(glm::vec3(globals[n] * glm::vec4(p, 1.0f)));
      }
      for (const auto& p : positions) {
        min_y = std::min(min_y, p.y);
        max_y = std::max(max_y, p.y);
      }
    }
  }
  if (min_y <= max_y) {
    floor_height_m_ = min_y;
    figure_height_m_ = max_y - min_y;
  }
}

ArmView::~ArmView() = default;

std::vector<glm::mat4> ArmView::posedGlobals(const ArmPoseSample& sample) const {
  return model_.globalTransforms(retargeter_->pose(sample.q_G_from_upperarm, sample.elbow_rad).local_pose);
}

glm::vec3 ArmView::shoulderWorld() const { return retargeter_->shoulderModel(); }

glm::vec3 ArmView::elbowWorld(const ArmPoseSample& sample) const {
  return shoulderWorld() + assets::modelFromG(armPose(sample.q_G_from_upperarm, sample.elbow_rad, geometry_).elbow_world_m);
}

glm::vec3 ArmView::wristWorld(const ArmPoseSample& sample) const {
  return shoulderWorld() + assets::modelFromG(armPose(sample.q_G_from_upperarm, sample.elbow_rad, geometry_).wrist_world_m);
}

glm::vec3 ArmView::renderedJointWorld(const ArmPoseSample& sample, int node) const {
  return glm::vec3(posedGlobals(sample).at(static_cast<std::size_t>(node))[3]);
}

gfx::FrameScene ArmView::scene(const ArmPoseSample& now, const std::vector<ArmPoseSample>& history,
                               const gfx::OrbitCamera& camera, const ArmViewOptions& options) const {
  gfx::FrameScene scene;
  scene.model = &model_;
  scene.gpu_model = gpu_model_.get();
  scene.node_globals = posedGlobals(now);
  for (std::size_t s = 0; s < model_.skins.size(); ++s) {
    scene.joint_matrices.push_back(assets::jointMatrices(model_, static_cast<int>(s), scene.node_globals));
  }
  if (options.highlight_tracked_arm) scene.joint_highlight = joint_highlight_;
  scene.camera = camera;
  scene.floor_height_m = floor_height_m_;
  if (options.trails && !history.empty()) {
    gfx::Trail elbow, wrist;
    elbow.color = {1.0f, 0.55f, 0.1f};
    wrist.color = {0.15f, 0.75f, 1.0f};
    elbow.fade_s = wrist.fade_s = static_cast<float>(options.trail_seconds);
    for (const auto& h : history) {
      const double age_s = now.t_s - h.t_s;
      if (age_s < 0.0 || age_s > options.trail_seconds) continue;
      const ArmPose pose = armPose(h.q_G_from_upperarm, h.elbow_rad, geometry_);
      elbow.points_world.push_back(shoulderWorld() + assets::modelFromG(pose.elbow_world_m));
      wrist.points_world.push_back(shoulderWorld() + assets::modelFromG(pose.wrist_world_m));
      elbow.age_s.push_back(static_cast<float>(age_s));
      wrist.age_s.push_back(static_cast<float>(age_s));
    }
    scene.trails = {elbow, wrist};
  }
  if (options.heading_fan && std::isfinite(now.heading_std_rad) && now.heading_std_rad > 0.0) {
    // The elbow turned about the vertical through the shoulder (G's z; the figure's up), so
    // the arc is where the elbow may be: wide for a level arm, none for one pointing straight down.
    const Eigen::Vector3d elbow_G_m = armPose(now.q_G_from_upperarm, now.elbow_rad, geometry_).elbow_world_m;
    const double half_rad = std::min(kHeadingFanSigmas * now.heading_std_rad, kPi);
    constexpr int kArcPoints = 33;
    gfx::Fan fan;
    fan.apex_world = shoulderWorld();
    for (int i = 0; i < kArcPoints; ++i) {
      const double angle_rad = -half_rad + 2.0 * half_rad * i / (kArcPoints - 1);
      fan.arc_world.push_back(shoulderWorld() +
                              assets::modelFromG(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()) * elbow_G_m));
    }
    // Pale blue, faint: it reads over the orange arm and the grey floor and hides neither.
    fan.fill_color = {0.7f, 0.88f, 1.0f, 0.22f};
    fan.edge_color = {0.8f, 0.93f, 1.0f, 0.75f};
    scene.fans.push_back(std::move(fan));
  }
  if (options.sensor_gizmo) {
    // The IMU sits halfway down the upper arm; its axes are the upper arm's frame (G at rest).
    glm::mat4 world_from_sensor = glm::mat4_cast(assets::modelFromG(now.q_G_from_upperarm)) * glm::mat4(assets::modelFromGMatrix());
    world_from_sensor[3] = glm::vec4(0.5f * (shoulderWorld() + elbowWorld(now)), 1.0f);
    scene.gizmo_world_from_sensor = world_from_sensor;
  }
  return scene;
}

gfx::OrbitCamera ArmView::defaultCamera() const {
  gfx::OrbitCamera camera;
  camera.target_world = {0.5f * shoulderWorld().x, floor_height_m_ + 0.55f * figure_height_m_, 0.0f};
  camera.applyPreset(gfx::CameraPreset::kThreeQuarter, geometry_.side == ArmSide::kRight);
  // Fit the figure's height (plus margin) into the vertical field of view.
  camera.distance_m = 1.25f * figure_height_m_ / (2.0f * std::tan(0.5f * camera.vertical_fov_rad));
  return camera;
}

}  // namespace armtracker::view
