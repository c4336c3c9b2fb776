#pragma once
// The panels' widgets that the test probe (ui_probe.hpp) can find: ImGui's own, each followed
// by probe::item under its visible label (the text before any "##id").
#include <imgui.h>

namespace armtracker::ui {

// A window drawn over the 3-D view that only shows (the banner, the status bar, the patient's
// view): no title or frame, never takes input or focus, sized to its contents.
inline constexpr ImGuiWindowFlags kOverlayWindowFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                                        ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize |
                                                        ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;

bool probedButton(const char* label);
bool probedSmallButton(const char* label);
// A combo box of `count` options; each option, while the list is open, is an item
// "<label>: <option>" (ImGui::Combo draws its options where the probe cannot see them), and
// the chosen option is the text "<label>.value".
bool probedCombo(const char* label, int* current, const char* const options[], int count);
// A width in multiples of the current font's size, so widgets grow with the text.
float emWidth(float ems);

}  // namespace armtracker::ui
