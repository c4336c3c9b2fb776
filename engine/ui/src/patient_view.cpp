#include "armtracker/ui/patient_view.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "armtracker/ui/imgui_layer.hpp"
#include "armtracker/ui/ui_probe.hpp"
#include "widgets.hpp"

namespace armtracker::ui {
namespace {

std::string clock(double seconds) {
  const int s = static_cast<int>(std::ceil(std::max(0.0, seconds)));
  char text[32];
  std::snprintf(text, sizeof text, "%d:%02d", s / 60, s % 60);
  return text;
}

std::string romInstruction(exercise::RomMovement movement) {
  switch (movement) {
    case exercise::RomMovement::kShoulderFlexion: return "Raise your arm in front of you, as high as you can";
    case exercise::RomMovement::kShoulderAbduction: return "Raise your arm out to the side, as high as you can";
    case exercise::RomMovement::kElbowFlexion: return "Bend your elbow as far as you can, then straighten it";
  }
  return "";
}

// Text of `px` pixels in the current window: the display font scaled down to it (or the UI
// font scaled up without it). Returns whether a font was pushed (pop it before End()).
bool textPx(float px) {
  ImFont* font = displayFont();
  if (font) ImGui::PushFont(font);
  ImGui::SetWindowFontScale(px / ImGui::GetFont()->FontSize);
  return font != nullptr;
}

// One line of large text in a window of its own, at `pos` with `pivot`; returns its rectangle.
ImVec4 bigText(const char* id, const std::string& text, float px, ImVec2 pos, ImVec2 pivot, ImVec4 colour, float max_width,
               ImVec4 background = ImVec4(0.02f, 0.03f, 0.05f, 0.72f)) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always, pivot);
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(max_width, 10000.0f));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, background);
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(px * 0.4f, px * 0.2f));
  ImVec4 r;
  if (ImGui::Begin(id, nullptr, kOverlayWindowFlags)) {
    const bool pushed = textPx(px);
    ImGui::PushTextWrapPos(max_width - px * 0.8f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    if (pushed) ImGui::PopFont();
    const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    r = ImVec4(at.x, at.y, at.x + size.x, at.y + size.y);
  }
  ImGui::End();
  ImGui::PopStyleVar();
  ImGui::PopStyleColor(2);
  return r;
}

}  // namespace

PatientScreen patientScreen(const ExerciseView& view) {
  PatientScreen s;
  if (view.phase == ExercisePhase::kIdle) return s;
  s.shown = true;
  const exercise::ExerciseProgress& p = view.progress;
  s.score = std::to_string(p.score) + " / " + std::to_string(p.max_score);
  s.time_left = clock(view.remaining_s);
  const exercise::ExerciseKind kind = view.request.config.kind;
  if (view.phase == ExercisePhase::kComplete) {
    s.complete = true;
    s.instruction = "Session complete";
    const exercise::ExerciseSummary* sum = view.summary ? &*view.summary : nullptr;
    s.summary.push_back("Score " + s.score);
    if (sum) {
      char line[160];
      if (kind == exercise::ExerciseKind::kReach) {
        std::snprintf(line, sizeof line, "Targets reached: %d of %d", p.touched, p.target_count);
        s.summary.push_back(line);
      } else {
        std::snprintf(line, sizeof line, "%s: %d", kind == exercise::ExerciseKind::kPathFollowing ? "Laps" : "Repetitions",
                      sum->repetitions);
        s.summary.push_back(line);
      }
      std::snprintf(line, sizeof line, "Time: %s", clock(sum->duration_s).c_str());
      s.summary.push_back(line);
      if (kind == exercise::ExerciseKind::kRangeOfMotion) {
        for (const exercise::RomGauge& g : view.gauges) {
          if (!g.normal_deg) continue;
          std::snprintf(line, sizeof line, "Best %s: %.0f\xC2\xB0 (normal %.0f\xC2\xB0)", g.name, g.session_max_deg, *g.normal_deg);
          s.summary.push_back(line);
        }
      }
    }
    if (view.status_is_error) {
      s.report = view.status;
      s.report_error = true;
    } else if (!view.report_dir.empty()) {
      s.report = "Report saved in " + view.report_dir;
    }
    return s;
  }
  if (view.phase == ExercisePhase::kPaused) {
    s.instruction = "Paused: rest for a moment";
    return s;
  }
  if (!std::isfinite(p.t_s)) {
    s.instruction = "Get ready: stand still with your arm out to the side";
    return s;
  }
  if (p.last_touch_t_s && p.t_s - *p.last_touch_t_s < kConfirmationS) {
    s.confirmation = "Well done! +" + std::to_string(p.last_touch_points);
    s.confirmation_age = std::clamp((p.t_s - *p.last_touch_t_s) / kConfirmationS, 0.0, 0.999);
  }
  switch (kind) {
    case exercise::ExerciseKind::kReach:
      if (p.active_target) {
        s.instruction = p.inside_target ? "Hold your hand in the target" : "Reach the green target";
        if (std::isfinite(p.target_remaining_s)) s.target_left_s = p.target_remaining_s;
      } else {
        s.instruction = "Get ready";
      }
      break;
    case exercise::ExerciseKind::kRangeOfMotion: s.instruction = romInstruction(view.request.config.movement); break;
    case exercise::ExerciseKind::kPathFollowing:
      s.instruction = p.on_path ? "Follow the blue path with your hand" : "Bring your hand back to the blue path";
      break;
  }
  return s;
}

void drawPatientView(const ExerciseView& view, float view_width, float display_height) {
  const PatientScreen s = patientScreen(view);
  probe::text("exercise.shown", s.shown ? "yes" : "no");
  probe::text("exercise.complete", s.complete ? "yes" : "no");
  if (!s.shown) return;
  const float h = display_height, w = view_width;
  const float instruction_px = std::clamp(h / 16.0f, 40.0f, 110.0f);
  const float info_px = std::clamp(h / 20.0f, 32.0f, 90.0f);
  const float margin = 0.02f * h;
  const ImVec4 white(1, 1, 1, 1), gold(1.0f, 0.85f, 0.3f, 1.0f), green(0.35f, 1.0f, 0.4f, 1.0f), red(1.0f, 0.4f, 0.35f, 1.0f);
  probe::text("exercise.instruction", s.instruction);
  probe::number("exercise.instruction_px", instruction_px);
  probe::text("exercise.score", s.score);
  probe::text("exercise.time_left", s.time_left);
  probe::number("exercise.time_left_s", view.remaining_s);
  probe::number("exercise.target_left_s", s.target_left_s.value_or(std::nan("")));
  probe::text("exercise.confirmation", s.confirmation);

  if (s.complete) {
    // The summary fills the middle of the view, on a dark card the figure shows around.
    const float title_px = std::clamp(h / 12.0f, 44.0f, 140.0f), line_px = info_px;
    ImGui::SetNextWindowPos(ImVec2(w * 0.5f, h * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(w * 0.6f, w - 2 * margin), 0), ImVec2(w - 2 * margin, h - 2 * margin));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.02f, 0.04f, 0.07f, 0.9f));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(line_px, line_px * 0.6f));
    if (ImGui::Begin("##patient_complete", nullptr, kOverlayWindowFlags)) {
      const bool pushed = textPx(title_px);
      ImGui::TextColored(green, "%s", s.instruction.c_str());
      ImGui::SetWindowFontScale(line_px / ImGui::GetFont()->FontSize);
      ImGui::PushTextWrapPos(w - 2 * margin - 2 * line_px);
      for (const std::string& line : s.summary) ImGui::TextColored(white, "%s", line.c_str());
      if (!s.report.empty()) {
        ImGui::SetWindowFontScale(0.7f * line_px / ImGui::GetFont()->FontSize);
        ImGui::Spacing();
        ImGui::TextColored(s.report_error ? red : ImVec4(0.8f, 0.85f, 0.9f, 1.0f), "%s", s.report.c_str());
      }
      ImGui::PopTextWrapPos();
      if (pushed) ImGui::PopFont();
      const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
      probe::rect("patient complete", at.x, at.y, at.x + size.x, at.y + size.y);
    }
    ImGui::End();
    ImGui::PopStyleVar();
    ImGui::PopStyleColor();
    std::string joined;
    for (const std::string& line : s.summary) joined += (joined.empty() ? "" : "\n") + line;
    probe::text("exercise.summary", joined);
    probe::text("exercise.report", s.report);
    return;
  }

  // Below the link banner's place (view_status.hpp), the instruction across the top.
  const float top = 0.075f * h;
  const ImVec4 instruction = bigText("##patient_instruction", s.instruction, instruction_px, ImVec2(w * 0.5f, top),
                                     ImVec2(0.5f, 0.0f), white, w - 2 * margin);
  probe::rect("patient instruction", instruction.x, instruction.y, instruction.z, instruction.w);
  const float row = instruction.w + margin;
  const ImVec4 score = bigText("##patient_score", "Score " + s.score, info_px, ImVec2(margin, row), ImVec2(0, 0), gold, w * 0.45f);
  probe::rect("patient score", score.x, score.y, score.z, score.w);
  const ImVec4 time = bigText("##patient_time", "Time left " + s.time_left, info_px, ImVec2(w - margin, row), ImVec2(1, 0),
                              view.remaining_s < 10.0 ? red : white, w * 0.45f);
  if (s.target_left_s) {
    // Under the session's time, at the side: the middle of the view is the figure's.
    char text[64];
    std::snprintf(text, sizeof text, "This target: %.0f s", std::ceil(*s.target_left_s));
    bigText("##patient_target", text, info_px, ImVec2(w - margin, time.w + margin), ImVec2(1.0f, 0.0f),
            *s.target_left_s < 3.0 ? red : gold, w * 0.45f);
  }

  if (!s.confirmation.empty()) {
    // A ring growing from the middle of the view and fading, around the words.
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    const float a = static_cast<float>(s.confirmation_age);
    const ImVec2 centre(w * 0.5f, h * 0.5f);
    const float radius = h * (0.08f + 0.22f * a);
    const ImU32 ring = ImGui::GetColorU32(ImVec4(0.35f, 1.0f, 0.4f, 1.0f - a));
    draw->AddCircle(centre, radius, ring, 96, h * 0.02f * (1.0f - 0.5f * a));
    const float px = std::clamp(h / 10.0f, 48.0f, 140.0f);
    bigText("##patient_well_done", s.confirmation, px, centre, ImVec2(0.5f, 0.5f), ImVec4(0.35f, 1.0f, 0.4f, 1.0f), w * 0.9f,
            ImVec4(0.0f, 0.0f, 0.0f, 0.55f * (1.0f - a)));
  }

  if (view.request.config.kind == exercise::ExerciseKind::kRangeOfMotion) {
    // Gauges at the lower left: the session's best (filled) and now (white tick) against the
    // normal range (the whole bar).
    const float px = std::clamp(h / 28.0f, 24.0f, 60.0f);
    ImGui::SetNextWindowPos(ImVec2(margin, h - 2.5f * px), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.02f, 0.03f, 0.05f, 0.72f));
    if (ImGui::Begin("##patient_gauges", nullptr, kOverlayWindowFlags)) {
      const bool pushed = textPx(px);
      const float bar_w = std::max(8.0f * px, 0.3f * w), bar_h = 0.6f * px;
      for (const exercise::RomGauge& g : view.gauges) {
        if (!g.normal_deg) continue;
        ImGui::Text("%s: best %.0f\xC2\xB0 of %.0f\xC2\xB0", g.name, g.session_max_deg, *g.normal_deg);
        const ImVec2 at = ImGui::GetCursorScreenPos();
        ImDrawList* draw = ImGui::GetWindowDrawList();
        const float best = static_cast<float>(std::clamp(g.session_max_deg / *g.normal_deg, 0.0, 1.0));
        const float now = static_cast<float>(std::clamp(g.current_deg / *g.normal_deg, 0.0, 1.0));
        draw->AddRectFilled(at, ImVec2(at.x + bar_w, at.y + bar_h), ImGui::GetColorU32(ImVec4(0.25f, 0.25f, 0.3f, 1.0f)));
        draw->AddRectFilled(at, ImVec2(at.x + bar_w * best, at.y + bar_h), ImGui::GetColorU32(green));
        draw->AddRectFilled(ImVec2(at.x + bar_w * now - 3.0f, at.y - 3.0f), ImVec2(at.x + bar_w * now + 3.0f, at.y + bar_h + 3.0f),
                            ImGui::GetColorU32(white));
        ImGui::Dummy(ImVec2(bar_w, bar_h + 0.3f * px));
        probe::number(std::string("exercise.gauge.") + g.name, g.session_max_deg);
      }
      if (pushed) ImGui::PopFont();
    }
    ImGui::End();
    ImGui::PopStyleColor();
  }
}

}  // namespace armtracker::ui
