#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "armtracker/ui/panels.hpp"
#include "armtracker/ui/ui_probe.hpp"
#include "widgets.hpp"

namespace armtracker::ui {
namespace {

constexpr float kMinColumnPx = 240.0f, kMinViewPx = 240.0f;

const char* tabName(PanelTab tab) {
  switch (tab) {
    case PanelTab::kCalibration: return "Calibration";
    case PanelTab::kTuning: return "Tuning";
    case PanelTab::kDevice: return "Device";
    case PanelTab::kRecording: return "Recording";
    case PanelTab::kExercise: return "Exercise";
  }
  return "";
}

}  // namespace

float steppedTextScale(float scale, int step) {
  if (step == 0) return 1.0f;
  return std::clamp(std::round(scale * 8.0f + static_cast<float>(step)) / 8.0f, kMinTextScale, kMaxTextScale);
}

PanelRect panelRect(int display_width, int display_height, const PanelLayout& layout) {
  const float display_w = static_cast<float>(display_width);
  const float wanted = layout.width_px > 0.0f ? layout.width_px
                                              : std::clamp(0.38f * display_w, 320.0f, 460.0f) * layout.text_scale;
  const float widest = std::max(kMinColumnPx, display_w - kMinViewPx);
  const float w = std::min(std::clamp(wanted, kMinColumnPx, widest), display_w);
  return {display_w - w, 0.0f, w, static_cast<float>(display_height)};
}

void drawPanels(const PanelViews& views, PanelEdits& edits, PanelStates& states, int display_width, int display_height) {
  const PanelRect rect = panelRect(display_width, display_height, states.layout);
  const float height = static_cast<float>(display_height);
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
  // Resizable from its left edge only: its height is the display's.
  ImGui::SetNextWindowSizeConstraints(ImVec2(kMinColumnPx, height),
                                      ImVec2(std::max(kMinColumnPx, static_cast<float>(display_width) - kMinViewPx), height));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoTitleBar;
  ImGui::Begin("armtracker", nullptr, flags);
  // A drag of the edge resized the window within Begin: the next frame is laid out by it.
  const float width_now = ImGui::GetWindowWidth();
  if (std::abs(width_now - rect.width) > 0.5f) states.layout.width_px = width_now;
  probe::number("panel.x", rect.x);
  probe::number("panel.width", rect.width);
  probe::number("text.scale", states.layout.text_scale);
  const auto tab = [&](PanelTab which) {
    const bool select = states.select_tab == which;
    const bool open = ImGui::BeginTabItem(tabName(which), nullptr, select ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None);
    probe::item(tabName(which));
    if (open) probe::text("tab", tabName(which));
    return open;
  };
  if (ImGui::BeginTabBar("tabs")) {
    if (tab(PanelTab::kCalibration)) {
      drawCalibrationPanel(views.calibration, edits.calibration, states.calibration);
      ImGui::EndTabItem();
    }
    if (tab(PanelTab::kTuning)) {
      drawNoisePanel(views.filter, edits.filter, states.noise);
      ImGui::EndTabItem();
    }
    if (tab(PanelTab::kDevice)) {
      drawDevicePanel(views.device, edits.device, states.device);
      ImGui::EndTabItem();
    }
    if (tab(PanelTab::kRecording)) {
      drawRecordingPanel(views.recording, edits.recording, states.recording);
      ImGui::EndTabItem();
    }
    if (tab(PanelTab::kExercise)) {
      drawExercisePanel(views.exercise, edits.exercise, states.exercise);
      ImGui::EndTabItem();
    }
    // The text size, at the bar's end; the next frame is drawn at the new size.
    if (ImGui::TabItemButton("A-", ImGuiTabItemFlags_Trailing)) {
      states.layout.text_scale = steppedTextScale(states.layout.text_scale, -1);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Smaller text (Ctrl+minus)");
    probe::item("A-");
    if (ImGui::TabItemButton("A+", ImGuiTabItemFlags_Trailing)) {
      states.layout.text_scale = steppedTextScale(states.layout.text_scale, +1);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Larger text (Ctrl+plus; Ctrl+0 resets)");
    probe::item("A+");
    ImGui::EndTabBar();
  }
  states.select_tab.reset();
  ImGui::End();
}

}  // namespace armtracker::ui
