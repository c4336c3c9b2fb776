// Headless EGL screenshots of known poses: geometry asserted on the pixels (the wrist that
// eqs. (5)–(8) compute projects onto the hand; a pose change moves the silhouette where it
// should), and the frames compared with reference images under a stated tolerance.
#include <doctest/doctest.h>

#include <stb/stb_image.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "armtracker/assets/arm_rig.hpp"
#include "armtracker/conventions.hpp"
#include "armtracker/gfx/image_io.hpp"
#include "armtracker/gfx/render_target.hpp"
#include "armtracker/gfx/renderer.hpp"
#include "armtracker/view/arm_view.hpp"
#include "gl_fixture.hpp"

using namespace armtracker;

namespace {

struct Shot {
  gfx::Image8 image;
  glm::mat4 clip_from_world;
};

struct Scene {
  test::GlFixture gl;
  gfx::Renderer renderer;
  view::ArmView arm_view{view::defaultModelPath(), ArmGeometry{}};
  gfx::OrbitCamera camera = [this] {
    auto c = arm_view.defaultCamera();
    c.applyPreset(gfx::CameraPreset::kFront, true);
    return c;
  }();

  Shot render(const view::ArmPoseSample& pose, int width, int height, bool overlays = false) {
    gfx::RenderTarget target(width, height, 4);
    view::ArmViewOptions options;
    options.trails = overlays;
    options.sensor_gizmo = overlays;
    renderer.draw(arm_view.scene(pose, {}, camera, options), target);
    renderer.resolve(target);
    return {target.readPixels(), camera.clipFromWorld(static_cast<float>(width) / static_cast<float>(height))};
  }
};

glm::ivec2 project(const Shot& shot, glm::vec3 world) {
  const glm::vec4 clip = shot.clip_from_world * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {static_cast<int>(std::lround((ndc.x * 0.5f + 0.5f) * static_cast<float>(shot.image.width))),
          static_cast<int>(std::lround((0.5f - ndc.y * 0.5f) * static_cast<float>(shot.image.height)))};
}

// The tracked arm's highlight is saturated orange (gfx::FrameScene::highlight_color); skin,
// floor and background are near-grey. Saturation separates them robustly under any lighting.
bool isTrackedArm(const std::uint8_t* rgba) {
  const int r = rgba[0], g = rgba[1], b = rgba[2];
  return r > 90 && r - b > 60 && r >= g;
}

// Whether any pixel within `radius` of p is the tracked arm (the joint centre projects
// inside the limb; one pixel of slack absorbs the rounding of the projection).
bool armNear(const gfx::Image8& image, glm::ivec2 p, int radius) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int x = p.x + dx, y = p.y + dy;
      if (x >= 0 && y >= 0 && x < image.width && y < image.height && isTrackedArm(image.pixel(x, y))) return true;
    }
  }
  return false;
}

view::ArmPoseSample pose(double angle_deg, Eigen::Vector3d axis_G, double elbow_deg) {
  view::ArmPoseSample s;
  s.q_G_from_upperarm = Eigen::Quaterniond(Eigen::AngleAxisd(angle_deg * kRadPerDeg, axis_G.normalized()));
  s.elbow_rad = elbow_deg * kRadPerDeg;
  return s;
}

// How many tracked-arm pixels lie on the tracked side of the figure's centre line (x_mid in
// pixels) and how many on the other.
struct OrangeBySide {
  int tracked_side = 0;
  int other_side = 0;
};

OrangeBySide orangeBySide(const gfx::Image8& image, int x_mid, bool tracked_on_left_of_image) {
  OrangeBySide count;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!isTrackedArm(image.pixel(x, y))) continue;
      ((x < x_mid) == tracked_on_left_of_image ? count.tracked_side : count.other_side)++;
    }
  }
  return count;
}

// The model tracked on `side`, in a T-pose with the elbow flexed 30°, seen from the front:
// the orange is on the tracked arm (at its elbow and wrist, on its half of the image) and
// nowhere on the other arm (not at its elbow or wrist, not on its half).
void checkHighlightOnTrackedSide(const std::filesystem::path& model_file, ArmSide side) {
  test::GlFixture gl;
  gfx::Renderer renderer;
  ArmGeometry geometry;
  geometry.side = side;
  const view::ArmView arm_view(model_file, geometry);
  gfx::OrbitCamera camera = arm_view.defaultCamera();
  camera.applyPreset(gfx::CameraPreset::kFront, side == ArmSide::kRight);
  const view::ArmPoseSample sample = pose(0, Eigen::Vector3d::UnitZ(), 30);
  gfx::RenderTarget target(640, 360, 4);
  view::ArmViewOptions options;
  options.trails = false;
  options.sensor_gizmo = false;
  renderer.draw(arm_view.scene(sample, {}, camera, options), target);
  renderer.resolve(target);
  const Shot shot{target.readPixels(), camera.clipFromWorld(640.0f / 360.0f)};

  const assets::ArmRig other = assets::findArmRig(arm_view.model(), side == ArmSide::kRight ? ArmSide::kLeft : ArmSide::kRight);
  const glm::ivec2 shoulder = project(shot, arm_view.shoulderWorld());
  const glm::ivec2 other_shoulder = project(shot, arm_view.renderedJointWorld(sample, other.upper_arm));
  const glm::ivec2 elbow = project(shot, arm_view.elbowWorld(sample));
  const glm::ivec2 wrist = project(shot, arm_view.wristWorld(sample));
  const glm::ivec2 other_elbow = project(shot, arm_view.renderedJointWorld(sample, other.lower_arm));
  const glm::ivec2 other_wrist = project(shot, arm_view.renderedJointWorld(sample, other.hand));
  const int x_mid = (shoulder.x + other_shoulder.x) / 2;
  const OrangeBySide count = orangeBySide(shot.image, x_mid, wrist.x < x_mid);
  const std::string label = model_file.filename().string() + (side == ArmSide::kRight ? ", right" : ", left");
  MESSAGE(label << " arm tracked: centre x " << x_mid << ", orange pixels " << count.tracked_side << " on the tracked side, "
                << count.other_side << " on the other");
  INFO(label);
  // The arms are on opposite halves of the image, or the halves say nothing.
  REQUIRE((wrist.x < x_mid) != (other_wrist.x < x_mid));
  CHECK(armNear(shot.image, elbow, 1));
  CHECK(armNear(shot.image, wrist, 1));
  CHECK_FALSE(armNear(shot.image, other_elbow, 3));
  CHECK_FALSE(armNear(shot.image, other_wrist, 3));
  // A highlighted upper arm, forearm and hand cover some 1200 pixels at 640x360 (a figure about
  // 270 px tall); the elbow and wrist checks above cover a few dozen. The other half has skin,
  // floor and background only, none of them orange.
  CHECK(count.tracked_side > 600);
  CHECK(count.other_side == 0);
}

}  // namespace

TEST_CASE("the tracked arm is highlighted on its side only: human.glb, left and right") {
  checkHighlightOnTrackedSide(view::defaultModelPath(), ArmSide::kLeft);
  checkHighlightOnTrackedSide(view::defaultModelPath(), ArmSide::kRight);
}

TEST_CASE("the tracked arm is highlighted on its side only: a third-party model (CesiumMan), left and right") {
  const std::filesystem::path file = std::filesystem::path(ARMTRACKER_SHARED_DIR) / "data" / "models" / "CesiumMan" / "CesiumMan.gltf";
  if (!std::filesystem::exists(file)) {
    MESSAGE("skipped: " << file << " is absent (the shared data is not on this machine)");
    return;
  }
  checkHighlightOnTrackedSide(file, ArmSide::kLeft);
  checkHighlightOnTrackedSide(file, ArmSide::kRight);
}

TEST_CASE("with the highlight turned off, no pixel of the figure is orange") {
  Scene scene;
  gfx::RenderTarget target(640, 360, 4);
  view::ArmViewOptions options;
  options.trails = false;
  options.sensor_gizmo = false;
  options.highlight_tracked_arm = false;
  scene.renderer.draw(scene.arm_view.scene(pose(0, Eigen::Vector3d::UnitZ(), 30), {}, scene.camera, options), target);
  scene.renderer.resolve(target);
  const gfx::Image8 image = target.readPixels();
  int orange = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) orange += isTrackedArm(image.pixel(x, y));
  }
  CHECK(orange == 0);
}

TEST_CASE("the wrist of eqs. (5)-(8) projects onto the rendered hand, in several poses") {
  Scene scene;
  const view::ArmPoseSample poses[] = {
      pose(0, Eigen::Vector3d::UnitZ(), 0),    // T-pose
      pose(0, Eigen::Vector3d::UnitZ(), 90),   // T-pose, forearm flexed forward
      pose(60, Eigen::Vector3d::UnitY(), 40),  // arm lowered 60°
      pose(-50, Eigen::Vector3d::UnitY(), 20), // arm raised 50°
  };
  for (const auto& p : poses) {
    const Shot shot = scene.render(p, 640, 360);
    const glm::ivec2 wrist = project(shot, scene.arm_view.wristWorld(p));
    const glm::ivec2 elbow = project(shot, scene.arm_view.elbowWorld(p));
    INFO("elbow " << p.elbow_rad << " rad: wrist projects to " << wrist.x << "," << wrist.y << ", elbow to " << elbow.x << ","
                  << elbow.y);
    CHECK(armNear(shot.image, wrist, 1));
    CHECK(armNear(shot.image, elbow, 1));
  }
}

TEST_CASE("lowering the arm moves the silhouette from the T-pose's wrist to the lowered wrist") {
  Scene scene;
  const auto up = pose(0, Eigen::Vector3d::UnitZ(), 0);
  const auto down = pose(80, Eigen::Vector3d::UnitY(), 0);  // x_G turned toward −z_G: the arm hangs
  const Shot shot_up = scene.render(up, 640, 360);
  const Shot shot_down = scene.render(down, 640, 360);
  const glm::ivec2 wrist_up = project(shot_up, scene.arm_view.wristWorld(up));
  const glm::ivec2 wrist_down = project(shot_down, scene.arm_view.wristWorld(down));
  // The two wrists are far apart on screen (the arm swept 80°) ...
  REQUIRE(glm::length(glm::vec2(wrist_up - wrist_down)) > 40.0f);
  // ... and the arm is drawn at each pose's wrist and gone from the other's.
  CHECK(armNear(shot_up.image, wrist_up, 1));
  CHECK_FALSE(armNear(shot_up.image, wrist_down, 3));
  CHECK(armNear(shot_down.image, wrist_down, 1));
  CHECK_FALSE(armNear(shot_down.image, wrist_up, 3));
  // The lowered wrist is below the raised one (image y grows downward).
  CHECK(wrist_down.y > wrist_up.y + 40);
}

TEST_CASE("frames match the reference images (llvmpipe) within the stated tolerance") {
  // Reference images: rendered by this renderer on Mesa llvmpipe from assets/models/human.glb
  // (tests/engine/reference/README.md). Regenerate after an intended visual change with
  // ARMTRACKER_UPDATE_REFERENCE=1 build/tests/engine/engine_tests -tc='*reference*'.
  Scene scene;
  const std::filesystem::path dir = std::filesystem::path(ARMTRACKER_SOURCE_DIR) / "tests" / "engine" / "reference";
  struct Case {
    const char* file;
    view::ArmPoseSample pose;
  };
  const Case cases[] = {{"tpose.png", pose(0, Eigen::Vector3d::UnitZ(), 0)},
                        {"reach.png", pose(40, Eigen::Vector3d::UnitZ(), 70)}};
  const bool update = std::getenv("ARMTRACKER_UPDATE_REFERENCE") != nullptr;
  for (const auto& c : cases) {
    const Shot shot = scene.render(c.pose, 320, 180, true);
    const auto path = dir / c.file;
    if (update) {
      gfx::writePng(path, shot.image);
      MESSAGE("wrote " << path);
      continue;
    }
    int w = 0, h = 0, n = 0;
    stbi_uc* reference = stbi_load(path.c_str(), &w, &h, &n, 4);
    REQUIRE_MESSAGE(reference, "cannot read reference " << path);
    REQUIRE(w == shot.image.width);
    REQUIRE(h == shot.image.height);
    // Tolerance: rasterisers may differ by an LSB of rounding per channel and by a few edge
    // pixels of MSAA coverage; a real change (a moved limb, lost shadow, wrong colour space)
    // shifts hundreds of pixels by far more.
    double sum = 0.0;
    std::size_t far_off = 0;
    for (std::size_t i = 0; i < shot.image.rgba.size(); ++i) {
      const int d = std::abs(static_cast<int>(shot.image.rgba[i]) - static_cast<int>(reference[i]));
      sum += d;
      if (d > 24) ++far_off;
    }
    stbi_image_free(reference);
    const double mean = sum / static_cast<double>(shot.image.rgba.size());
    const double far_fraction = static_cast<double>(far_off) / static_cast<double>(shot.image.rgba.size());
    MESSAGE(std::string(c.file) << ": mean |difference| " << mean << " / 255, " << far_fraction * 100.0 << " % of channels off by > 24");
    CHECK(mean < 1.0);
    CHECK(far_fraction < 0.003);
  }
}

TEST_CASE("partial resolve: the shipped human in any pose, with trails and gizmo, resolves to the very pixels of a full resolve") {
  Scene s;
  view::ArmViewOptions options;
  options.trails = true;
  options.sensor_gizmo = true;
  const int width = 320, height = 180;
  gfx::RenderTarget target(width, height, 4);
  std::vector<view::ArmPoseSample> history;
  long region_pixels = 0;
  int poses = 0;
  for (double t = 0.0; t < 3.0; t += 0.05) {
    view::ArmPoseSample pose;
    pose.t_s = t;
    pose.q_G_from_upperarm = Eigen::AngleAxisd(1.4 * std::sin(1.3 * t), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(1.2 * std::sin(0.9 * t), Eigen::Vector3d::UnitY());
    pose.elbow_rad = 1.2 + 1.1 * std::sin(2.1 * t);
    history.push_back(pose);
    if (history.size() % 10 != 0) continue;
    for (const gfx::CameraPreset preset :
         {gfx::CameraPreset::kFront, gfx::CameraPreset::kSide, gfx::CameraPreset::kTop, gfx::CameraPreset::kThreeQuarter}) {
      s.camera.applyPreset(preset, true);
      const gfx::FrameScene scene = s.arm_view.scene(pose, history, s.camera, options);
      s.renderer.draw(scene, target);  // a new camera: the background is redrawn, resolved whole
      s.renderer.resolve(target);
      CHECK_FALSE(s.renderer.lastDrawnRegion().has_value());
      s.renderer.draw(scene, target);  // the same camera: partial
      s.renderer.resolve(target);
      const auto partial = target.readPixels().rgba;
      const auto region = s.renderer.lastDrawnRegion();
      REQUIRE(region.has_value());
      region_pixels += static_cast<long>(region->x1 - region->x0) * (region->y1 - region->y0);
      ++poses;
      target.resolve();
      INFO("t " << t << " s, preset " << static_cast<int>(preset));
      CHECK(partial == target.readPixels().rgba);
    }
  }
  const double mean_fraction = static_cast<double>(region_pixels) / (static_cast<double>(poses) * width * height);
  MESSAGE("partial resolve: " << poses << " frames, mean region " << 100.0 * mean_fraction << " % of the frame");
  CHECK(mean_fraction < 0.8);  // it does save work
}

TEST_CASE("partial resolve: frame after frame of a moving arm, the background takes back what the arm left") {
  Scene s;
  gfx::Renderer reference_renderer;  // full resolves, into its own target
  view::ArmViewOptions options;
  options.trails = true;
  const int width = 320, height = 180;
  gfx::RenderTarget target(width, height, 4), reference(width, height, 4);
  std::vector<view::ArmPoseSample> history;
  int partial_frames = 0, differing = 0;
  for (int frame = 0; frame < 40; ++frame) {
    view::ArmPoseSample pose;
    pose.t_s = frame / 30.0;
    // Fast enough that each frame's rectangle leaves part of the last one behind.
    pose.q_G_from_upperarm = Eigen::AngleAxisd(1.5 * std::sin(0.4 * frame), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.8 * std::cos(0.3 * frame), Eigen::Vector3d::UnitY());
    pose.elbow_rad = 1.0 + std::sin(0.5 * frame);
    history.push_back(pose);
    if (frame == 20) s.camera.orbit(0.4f, 0.0f);  // one redraw of the background midway
    const gfx::FrameScene scene = s.arm_view.scene(pose, history, s.camera, options);
    s.renderer.draw(scene, target);
    s.renderer.resolve(target);
    partial_frames += s.renderer.lastDrawnRegion().has_value();
    reference_renderer.draw(scene, reference);
    reference.resolve();
    differing += target.readPixels().rgba != reference.readPixels().rgba;
  }
  CHECK(partial_frames >= 36);
  CHECK(differing == 0);
}
