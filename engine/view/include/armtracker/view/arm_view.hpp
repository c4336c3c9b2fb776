#pragma once
// The tracked arm as a scene: a glTF human posed from the tracker's state (upper-arm
// orientation q_u in the paper's frame G and the elbow angle), the elbow and wrist paths as
// fading trails (the paper's Fig. 9), the IMU's axes. One ArmView per model; the window, the
// headless viewer and screenshots all draw through it, so they show the same pixels.
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "armtracker/assets/arm_rig.hpp"
#include "armtracker/assets/model.hpp"
#include "armtracker/gfx/gpu_model.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"

namespace armtracker::assets {
class ArmRetargeter;
}

namespace armtracker::view {

// What the scene needs of one tracker state.
struct ArmPoseSample {
  double t_s = 0.0;
  Eigen::Quaterniond q_G_from_upperarm = Eigen::Quaterniond::Identity();
  double elbow_rad = 0.0;
  // 1σ of the upper arm's heading about G's vertical, rad (pipeline::ArmState::heading_std_rad);
  // NaN: unknown (no fan is drawn).
  double heading_std_rad = std::numeric_limits<double>::quiet_NaN();
};

struct ArmViewOptions {
  bool trails = true;
  double trail_seconds = 4.0;  // history drawn, and the age at which a point has faded out
  bool sensor_gizmo = true;
  // The tracked arm (the rig's upper arm and every joint below it: forearm, hand, fingers)
  // drawn in the scene's highlight colour, on whichever side is tracked, for any rigged model.
  bool highlight_tracked_arm = true;
  // The heading uncertainty as a faint fan at the elbow: the elbow turned about the vertical
  // through the shoulder by ±kHeadingFanSigmas σ of the sample's heading_std_rad (off by default;
  // the viewer's H key and --heading-fan).
  bool heading_fan = false;
};

// The fan spans ±2σ: where the elbow lies 95 % of the time if the std is honest.
inline constexpr double kHeadingFanSigmas = 2.0;

class ArmView {
 public:
  // Loads (.gltf/.glb) or takes a model, finds the arm's joints and fits the model to the
  // geometry (l_u, l_f). Throws assets::AssetError naming the file and what is missing. A GL
  // context must be current (the model is uploaded).
  ArmView(const std::filesystem::path& model_file, const ArmGeometry& geometry, const assets::RigOverrides& overrides = {});
  ArmView(assets::Model model, const ArmGeometry& geometry, const assets::RigOverrides& overrides = {});
  ~ArmView();

  // The scene for the newest state, with the trails of `history` (oldest first, newest last;
  // may be empty). The camera is the caller's.
  gfx::FrameScene scene(const ArmPoseSample& now, const std::vector<ArmPoseSample>& history,
                        const gfx::OrbitCamera& camera, const ArmViewOptions& options = {}) const;

  // Where eqs. (5)–(8) put the joints for a state, in the scene's world (= glTF model space):
  // the shoulder of the fitted model plus R_model_from_G times the tracker's positions.
  glm::vec3 shoulderWorld() const;
  glm::vec3 elbowWorld(const ArmPoseSample& sample) const;
  glm::vec3 wristWorld(const ArmPoseSample& sample) const;
  // The rendered joints of the posed model (what the 5 mm retargeting test compares).
  glm::vec3 renderedJointWorld(const ArmPoseSample& sample, int node) const;

  // A camera that frames the whole figure from the front three-quarter of the tracked side.
  gfx::OrbitCamera defaultCamera() const;
  const assets::Model& model() const { return model_; }
  const assets::ArmRig& rig() const { return rig_; }
  const ArmGeometry& geometry() const { return geometry_; }
  std::size_t triangleCount() const { return gpu_model_->triangleCount(); }

 private:
  std::vector<glm::mat4> posedGlobals(const ArmPoseSample& sample) const;

  assets::Model model_;
  ArmGeometry geometry_;
  assets::ArmRig rig_;
  std::vector<std::vector<float>> joint_highlight_;  // per skin, per joint: 1 = the tracked arm's
  std::unique_ptr<assets::ArmRetargeter> retargeter_;
  std::unique_ptr<gfx::GpuModel> gpu_model_;
  float floor_height_m_ = 0.0f;
  float figure_height_m_ = 1.7f;
};

// The default model: $ARMTRACKER_MODEL when set, else assets/models/human.glb of the source
// tree (compiled in), else ../assets/models/human.glb next to the executable.
std::filesystem::path defaultModelPath();

}  // namespace armtracker::view
