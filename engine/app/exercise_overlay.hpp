#pragma once
// The exercise overlay (tracker/exercise/session.hpp, positions in G relative to the
// shoulder) added to a renderer scene: markers become gfx::Marker discs, the path a
// gfx::Trail that does not fade. World = the view's shoulder + R_model_from_G · p_G
// (assets/tracker_frame.hpp), the mapping ArmView uses for the elbow and wrist trails.
#include <glm/glm.hpp>

#include "armtracker/exercise/session.hpp"
#include "armtracker/gfx/renderer.hpp"

namespace armtracker::cli {

// Markers, the path, and the reach guide (a line from the wrist to the active target).
void addExerciseOverlay(const exercise::ExerciseOverlay& overlay, const glm::vec3& shoulder_world,
                        gfx::FrameScene& scene);
// For exercise::kTouchConfirmationS after a target was touched: a disc at it that grows to three times its
// radius and fades out (the patient view's "Well done!" goes with it).
void addTouchConfirmation(const exercise::ExerciseProgress& progress, const glm::vec3& shoulder_world, gfx::FrameScene& scene);

}  // namespace armtracker::cli
