#pragma once
// The patient-facing view: what the person doing the exercise sees over the 3-D view while a
// session runs (the Exercise tab, panels.hpp, is the therapist's side). Large words, legible
// from 3 m: an instruction ("Reach the green target") at the top, the score out of its
// maximum and the session's time left beneath it, a reach target's own countdown, a growing
// green ring and "Well done! +N" for kConfirmationS after each touched target, range-of-motion
// gauges (the session's best against the normal range), and at the end "Session complete" with
// the summary and where the report was written (or why it was not, in red).
//
// Text sizes follow the view's height (instruction height / 16: 56 px on a 900 px window),
// drawn with the layer's display font (imgui_layer.hpp) so they stay sharp. Everything lies in
// the 3-D view, [0, view_width), never over the panels. The words are patientScreen(), kept
// apart from the drawing so tests/ui checks them; the window publishes them to the test probe
// (ui_probe.hpp) as exercise.instruction, exercise.score, exercise.time_left,
// exercise.target_left, exercise.confirmation, exercise.complete, exercise.summary and
// exercise.report.
#include <optional>
#include <string>
#include <vector>

#include "armtracker/ui/panels.hpp"

namespace armtracker::ui {

// How long the confirmation of a touched target shows, s of exercise time.
inline constexpr double kConfirmationS = exercise::kTouchConfirmationS;

struct PatientScreen {
  bool shown = false;         // a session runs, is paused, or has just completed
  std::string instruction;    // "Reach the green target", "Paused", "Session complete", ...
  std::string score;          // "120 / 800"
  std::string time_left;      // the session's, "1:54"
  std::optional<double> target_left_s;  // reach: the active target's time left
  std::string confirmation;   // "Well done! +87" while it shows, else ""
  double confirmation_age = 0.0;  // [0, 1): how far through its kConfirmationS
  bool complete = false;
  std::vector<std::string> summary;  // complete: one line each
  std::string report;         // complete: "Report saved in DIR", the error, or "" (no report)
  bool report_error = false;
};
PatientScreen patientScreen(const ExerciseView& view);

// Between ImGuiLayer::beginFrame() and endFrame(), over the view [0, view_width) of a display
// display_height tall (window coordinates). Draws nothing while no session is shown.
void drawPatientView(const ExerciseView& view, float view_width, float display_height);

}  // namespace armtracker::ui
