#include "exercise_overlay.hpp"

#include "armtracker/assets/tracker_frame.hpp"

#include <algorithm>
#include <cmath>

namespace armtracker::cli {

void addExerciseOverlay(const exercise::ExerciseOverlay& overlay, const glm::vec3& shoulder_world,
                        gfx::FrameScene& scene) {
  for (const exercise::OverlayMarker& m : overlay.markers) {
    gfx::Marker marker;
    marker.position_world = shoulder_world + assets::modelFromG(m.position_G_m);
    marker.radius_m = static_cast<float>(m.radius_m);
    marker.color = glm::vec4(m.rgba.x(), m.rgba.y(), m.rgba.z(), m.rgba.w());
    scene.markers.push_back(marker);
  }
  if (overlay.guide_G_m.size() == 2) {
    gfx::Trail guide;
    guide.color = glm::vec3(overlay.guide_rgba.x(), overlay.guide_rgba.y(), overlay.guide_rgba.z());
    guide.width_m = 0.012f;
    for (const Eigen::Vector3d& p : overlay.guide_G_m) guide.points_world.push_back(shoulder_world + assets::modelFromG(p));
    guide.age_s.assign(2, 0.0f);
    scene.trails.push_back(std::move(guide));
  }
  if (overlay.path_G_m.size() < 2) return;
  gfx::Trail path;
  path.color = glm::vec3(overlay.path_rgba.x(), overlay.path_rgba.y(), overlay.path_rgba.z());
  path.width_m = 0.01f;
  // Age 0 everywhere: the path is drawn at full opacity (a trail's alpha is 1 − age / fade).
  for (const Eigen::Vector3d& p : overlay.path_G_m) path.points_world.push_back(shoulder_world + assets::modelFromG(p));
  if (overlay.path_closed) path.points_world.push_back(path.points_world.front());
  path.age_s.assign(path.points_world.size(), 0.0f);
  scene.trails.push_back(std::move(path));
}

void addTouchConfirmation(const exercise::ExerciseProgress& progress, const glm::vec3& shoulder_world, gfx::FrameScene& scene) {
  if (!progress.last_touch_t_s || !std::isfinite(progress.t_s)) return;
  const double age = (progress.t_s - *progress.last_touch_t_s) / exercise::kTouchConfirmationS;
  if (age < 0.0 || age >= 1.0) return;
  gfx::Marker ring;
  ring.position_world = shoulder_world + assets::modelFromG(progress.last_touch_G_m);
  ring.radius_m = static_cast<float>(0.08 * (1.0 + 2.0 * age));
  ring.color = glm::vec4(0.3f, 1.0f, 0.35f, static_cast<float>(0.6 * (1.0 - age)));
  scene.markers.push_back(ring);
}

}  // namespace armtracker::cli
