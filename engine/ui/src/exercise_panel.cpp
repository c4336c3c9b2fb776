// The Exercise tab (panels.hpp): the therapist chooses the exercise, its level and length and
// the patient, then starts, pauses and stops it; ViewerSession runs it and writes the report.
// What the patient sees meanwhile is patient_view.cpp.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "armtracker/ui/panels.hpp"
#include "armtracker/ui/ui_probe.hpp"
#include "widgets.hpp"

namespace armtracker::ui {
namespace {

const ImVec4 kErrorColour(0.95f, 0.35f, 0.3f, 1.0f);
const ImVec4 kOkColour(0.45f, 0.85f, 0.45f, 1.0f);

constexpr const char* kKinds[] = {"reach", "range of motion", "path"};
constexpr exercise::ExerciseKind kKindValues[] = {exercise::ExerciseKind::kReach, exercise::ExerciseKind::kRangeOfMotion,
                                                  exercise::ExerciseKind::kPathFollowing};
constexpr const char* kLevels[] = {"1", "2", "3"};
constexpr const char* kMovements[] = {"shoulder flexion", "shoulder abduction", "elbow flexion"};
constexpr exercise::RomMovement kMovementValues[] = {exercise::RomMovement::kShoulderFlexion,
                                                     exercise::RomMovement::kShoulderAbduction,
                                                     exercise::RomMovement::kElbowFlexion};
constexpr const char* kShapes[] = {"circle", "figure eight", "line"};
constexpr exercise::PathShape kShapeValues[] = {exercise::PathShape::kCircle, exercise::PathShape::kFigureEight,
                                                exercise::PathShape::kLine};
constexpr int kMinDurationS = 5, kMaxDurationS = 3600;

template <class T, std::size_t N>
T pick(const T (&values)[N], int index) {
  return values[std::clamp(index, 0, static_cast<int>(N) - 1)];
}

}  // namespace

const char* exercisePhaseName(ExercisePhase phase) {
  switch (phase) {
    case ExercisePhase::kIdle: return "idle";
    case ExercisePhase::kRunning: return "running";
    case ExercisePhase::kPaused: return "paused";
    case ExercisePhase::kComplete: return "complete";
  }
  return "";
}

ExerciseRequest exerciseRequest(const ExercisePanelState& state) {
  ExerciseRequest r;
  r.config.kind = pick(kKindValues, state.kind);
  r.config.level = std::clamp(state.level, 0, 2) + 1;
  r.config.movement = pick(kMovementValues, state.movement);
  r.config.shape = pick(kShapeValues, state.shape);
  r.duration_s = std::clamp(state.duration_s, kMinDurationS, kMaxDurationS);
  r.patient_id = state.patient_id;
  r.patient_name = state.patient_name;
  r.report_folder = state.report_folder;
  r.report_in_subfolder = true;
  return r;
}

void drawExercisePanel(const ExerciseView& view, ExerciseEdits& edits, ExercisePanelState& state) {
  const bool active = view.phase == ExercisePhase::kRunning || view.phase == ExercisePhase::kPaused;
  ImGui::TextUnformatted("Exercise session");
  ImGui::BeginDisabled(active);
  ImGui::SetNextItemWidth(emWidth(10.0f));
  probedCombo("exercise", &state.kind, kKinds, IM_ARRAYSIZE(kKinds));
  if (state.kind == 1) {
    ImGui::SetNextItemWidth(emWidth(10.0f));
    probedCombo("movement", &state.movement, kMovements, IM_ARRAYSIZE(kMovements));
  } else if (state.kind == 2) {
    ImGui::SetNextItemWidth(emWidth(10.0f));
    probedCombo("shape", &state.shape, kShapes, IM_ARRAYSIZE(kShapes));
  }
  ImGui::SetNextItemWidth(emWidth(10.0f));
  probedCombo("level", &state.level, kLevels, IM_ARRAYSIZE(kLevels));
  ImGui::SetNextItemWidth(emWidth(10.0f));
  // No +/- buttons: a click selects the number, typing replaces it.
  ImGui::InputInt("duration [s]", &state.duration_s, 0, 0, ImGuiInputTextFlags_AutoSelectAll);
  probe::item("duration [s]");
  if (ImGui::IsItemDeactivatedAfterEdit()) state.duration_s = std::clamp(state.duration_s, kMinDurationS, kMaxDurationS);

  ImGui::Separator();
  ImGui::TextUnformatted("Patient");
  ImGui::SetNextItemWidth(emWidth(10.0f));
  ImGui::InputText("id", state.patient_id, sizeof state.patient_id, ImGuiInputTextFlags_AutoSelectAll);
  probe::item("patient id");
  ImGui::SetNextItemWidth(emWidth(10.0f));
  ImGui::InputText("name", state.patient_name, sizeof state.patient_name, ImGuiInputTextFlags_AutoSelectAll);
  probe::item("patient name");
  ImGui::EndDisabled();
  // The arm comes from the calibration profile in use: an exercise placed for another arm
  // than the tracked one would put its targets out of reach.
  const ArmGeometry& g = view.geometry;
  ImGui::Text("%s arm, upper arm %.3f m, forearm %.3f m", g.side == ArmSide::kLeft ? "left" : "right", g.upper_arm_length_m,
              g.forearm_length_m);
  ImGui::TextDisabled("(the profile in use: change it in the Calibration tab)");
  char arm[128];
  std::snprintf(arm, sizeof arm, "%s %.3f %.3f", g.side == ArmSide::kLeft ? "left" : "right", g.upper_arm_length_m,
                g.forearm_length_m);
  probe::text("exercise.arm", arm);

  ImGui::Separator();
  ImGui::BeginDisabled(active);
  ImGui::TextUnformatted("report folder (empty: no report)");
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputText("##report_folder", state.report_folder, sizeof state.report_folder, ImGuiInputTextFlags_AutoSelectAll);
  probe::item("report folder");
  ImGui::EndDisabled();

  if (!active) {
    if (probedButton("Start exercise")) edits.start = exerciseRequest(state);
    if (view.phase == ExercisePhase::kComplete) {
      ImGui::SameLine();
      if (probedButton("Clear summary")) edits.dismiss = true;
    }
  } else {
    if (probedButton(view.phase == ExercisePhase::kPaused ? "Resume exercise" : "Pause exercise")) {
      edits.paused = view.phase != ExercisePhase::kPaused;
    }
    ImGui::SameLine();
    if (probedButton("Stop exercise")) edits.stop = true;
    const exercise::ExerciseProgress& p = view.progress;
    ImGui::Text("%s: %.0f s of %.0f s, score %d / %d", exercisePhaseName(view.phase), view.elapsed_s, view.request.duration_s,
                p.score, p.max_score);
    if (view.request.config.kind == exercise::ExerciseKind::kReach) {
      ImGui::Text("targets: %d touched, %d missed of %d", p.touched, p.missed, p.target_count);
    }
  }
  ImGui::TextDisabled("P shows or hides these panels");
  if (!view.status.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, view.status_is_error ? kErrorColour : kOkColour);
    ImGui::TextWrapped("%s", view.status.c_str());
    probe::item("exercise status");
    ImGui::PopStyleColor();
  }
  probe::text("exercise.phase", exercisePhaseName(view.phase));
  probe::text("exercise.status", view.status);
  probe::text("exercise.error", view.status_is_error ? "yes" : "no");
  // The chosen patient's last sessions, from the history the sessions go into.
  if (!view.history.empty()) {
    ImGui::Separator();
    ImGui::Text("Last sessions of %s (newest first):", state.patient_id);
    std::string lines;
    for (const std::string& line : view.history) {
      ImGui::TextWrapped("%s", line.c_str());
      lines += line + "\n";
    }
    probe::text("exercise.history", lines);
  }
}

}  // namespace armtracker::ui
