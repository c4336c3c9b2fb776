#include "widgets.hpp"

#include <imgui.h>

#include <cstring>
#include <string>
#include <string_view>

#include "armtracker/ui/ui_probe.hpp"

namespace armtracker::ui {
namespace {

std::string_view visible(const char* label) {
  const char* hidden = std::strstr(label, "##");
  return hidden ? std::string_view(label, static_cast<std::size_t>(hidden - label)) : std::string_view(label);
}

}  // namespace

bool probedButton(const char* label) {
  const bool pressed = ImGui::Button(label);
  probe::item(visible(label));
  return pressed;
}

bool probedSmallButton(const char* label) {
  const bool pressed = ImGui::SmallButton(label);
  probe::item(visible(label));
  return pressed;
}

bool probedCombo(const char* label, int* current, const char* const options[], int count) {
  const bool valid = *current >= 0 && *current < count;
  bool changed = false;
  const bool open = ImGui::BeginCombo(label, valid ? options[*current] : "");
  probe::item(visible(label));
  probe::text(std::string(visible(label)) + ".value", valid ? options[*current] : "");
  if (open) {
    for (int i = 0; i < count; ++i) {
      const bool selected = i == *current;
      if (ImGui::Selectable(options[i], selected)) {
        changed = *current != i;
        *current = i;
      }
      probe::item(std::string(visible(label)) + ": " + options[i]);
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  return changed;
}

float emWidth(float ems) { return ems * ImGui::GetFontSize(); }

}  // namespace armtracker::ui
