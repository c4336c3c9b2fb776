// The calibration tab: the wizard's steps with progress and pass/fail, the magnetometer's
// 3-D sample view with its coverage meter and residual, and the per-user profiles.
#include <imgui.h>

#include <cstdio>

#include "armtracker/conventions.hpp"
#include "armtracker/ui/panels.hpp"
#include "armtracker/ui/ui_probe.hpp"
#include "widgets.hpp"
#include "plot.hpp"

namespace armtracker::ui {

namespace {

using calibration::StepPhase;
using calibration::WizardStep;

ImVec4 phaseColour(StepPhase phase) {
  switch (phase) {
    case StepPhase::kPassed: return ImVec4(0.35f, 0.85f, 0.4f, 1.0f);
    case StepPhase::kFailed: return ImVec4(0.95f, 0.35f, 0.3f, 1.0f);
    case StepPhase::kCollecting: return ImVec4(0.95f, 0.8f, 0.3f, 1.0f);
    case StepPhase::kWaiting: break;
  }
  return ImVec4(0.8f, 0.8f, 0.8f, 1.0f);
}

void magnetometerView(const calibration::CalibrationWizard& wizard, float width) {
  const auto& samples = wizard.magSamples();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1.0;
  const auto& fit = wizard.magFit();
  if (fit && fit->calibration.field_norm_ut > 0.0) {
    centre = fit->calibration.hard_iron_ut;
    radius = fit->calibration.field_norm_ut;
  } else if (!samples.empty()) {
    for (const auto& s : samples) centre += s / static_cast<double>(samples.size());
    radius = 0.0;
    for (const auto& s : samples) radius = std::max(radius, (s - centre).norm());
  }
  detail::plotCloud("##mag_cloud", samples, centre, radius, std::min(width, 220.0f));
  // The bar fills with the coverage itself, so its fill and its figure agree; the goal is
  // printed beside it.
  const double coverage = fit ? fit->coverage_fraction : 0.0;
  const double goal = wizard.params().magnetometer.min_coverage_fraction;
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "coverage %.0f%% (%.0f%% needed)", 100.0 * coverage, 100.0 * goal);
  ImGui::ProgressBar(static_cast<float>(coverage), ImVec2(-1.0f, 0.0f), overlay);
  if (fit) {
    ImGui::Text("%zu samples; residual %.2f uT (%.1f%% of |B|); axis ratio %.2f", fit->used_samples, fit->rms_residual_ut,
                fit->calibration.field_norm_ut > 0 ? 100.0 * fit->rms_residual_ut / fit->calibration.field_norm_ut : 0.0,
                fit->axis_ratio);
  } else {
    ImGui::Text("%zu samples", samples.size());
  }
}

}  // namespace

void drawCalibrationPanel(const CalibrationView& view, CalibrationEdits& edits, CalibrationPanelState& state) {
  if (!view.wizard) {
    ImGui::TextDisabled("no calibration session");
    return;
  }
  const calibration::CalibrationWizard& wizard = *view.wizard;
  // The step list: what became of each step (ok, failed, skipped), the current one highlighted.
  const calibration::CalibrationProfile& profile = wizard.profile();
  for (int i = 0; i < calibration::kWizardStepCount; ++i) {
    const auto step = static_cast<WizardStep>(i);
    const calibration::StepOutcome outcome = wizard.outcome(step);
    char label[64];
    if (outcome == calibration::StepOutcome::kNotDone || step == WizardStep::kDone) {
      std::snprintf(label, sizeof label, "%d. %s", i + 1, calibration::wizardStepName(step));
    } else {
      std::snprintf(label, sizeof label, "%d. %s [%s]", i + 1, calibration::wizardStepName(step),
                    calibration::stepOutcomeName(outcome));
    }
    const bool coloured = outcome == calibration::StepOutcome::kPassed || outcome == calibration::StepOutcome::kFailed;
    if (coloured) {
      ImGui::PushStyleColor(ImGuiCol_Text, phaseColour(outcome == calibration::StepOutcome::kPassed ? StepPhase::kPassed
                                                                                                   : StepPhase::kFailed));
    }
    if (ImGui::Selectable(label, wizard.step() == step)) edits.go_to = step;
    probe::item(calibration::wizardStepName(step));
    probe::text(std::string("wizard.outcome.") + calibration::wizardStepName(step), calibration::stepOutcomeName(outcome));
    if (coloured) ImGui::PopStyleColor();
  }
  ImGui::Separator();
  ImGui::Text("Step %d of %d: %s", static_cast<int>(wizard.step()) + 1, calibration::kWizardStepCount,
              calibration::wizardStepName(wizard.step()));
  ImGui::TextColored(phaseColour(wizard.phase()), "[%s]", calibration::stepPhaseName(wizard.phase()));
  ImGui::TextWrapped("%s", wizard.message().c_str());
  if (!view.simulated_person.empty()) ImGui::TextDisabled("Simulated person: %s", view.simulated_person.c_str());
  probe::text("person", view.simulated_person);
  probe::text("wizard.step", calibration::wizardStepName(wizard.step()));
  probe::text("wizard.phase", calibration::stepPhaseName(wizard.phase()));
  probe::text("wizard.message", wizard.message());
  probe::text("wizard.complete", wizard.complete() ? "yes" : "no");
  switch (wizard.step()) {
    case WizardStep::kArm:
      if (ImGui::RadioButton("right arm", profile.geometry.side == ArmSide::kRight)) edits.side = ArmSide::kRight;
      probe::item("right arm");
      ImGui::SameLine();
      if (ImGui::RadioButton("left arm", profile.geometry.side == ArmSide::kLeft)) edits.side = ArmSide::kLeft;
      probe::item("left arm");
      break;
    case WizardStep::kSegments:
      ImGui::SetNextItemWidth(emWidth(8.0f));
      ImGui::InputFloat("upper arm [m]", &state.upper_arm_m, 0.005f, 0.05f, "%.3f");
      ImGui::SetNextItemWidth(emWidth(8.0f));
      ImGui::InputFloat("forearm [m]", &state.forearm_m, 0.005f, 0.05f, "%.3f");
      if (probedButton("Use measured")) edits.measured_segments_m = std::pair<double, double>(state.upper_arm_m, state.forearm_m);
      ImGui::SetNextItemWidth(emWidth(8.0f));
      ImGui::InputFloat("height [m]", &state.height_m, 0.01f, 0.1f, "%.2f");
      if (probedButton("Estimate from height (0.186 H, 0.146 H)")) edits.height_m = state.height_m;
      ImGui::Text("now: upper arm %.3f m, forearm %.3f m", profile.geometry.upper_arm_length_m, profile.geometry.forearm_length_m);
      break;
    case WizardStep::kPotentiometer:
    case WizardStep::kGyroBias:
    case WizardStep::kTPose:
      if (wizard.phase() == StepPhase::kCollecting) {
        ImGui::ProgressBar(static_cast<float>(wizard.progress()));
        if (wizard.repeats() > 0) ImGui::Text("repeated %d time(s) after motion", wizard.repeats());
      } else if (probedButton(wizard.step() == WizardStep::kPotentiometer && wizard.potAtFlexedPoint() ? "Begin (flexed)"
                                                                                                         : "Begin")) {
        edits.begin = true;
      }
      break;
    case WizardStep::kMagnetometer:
      if (wizard.phase() != StepPhase::kCollecting && probedButton("Begin")) edits.begin = true;
      magnetometerView(wizard, ImGui::GetContentRegionAvail().x);
      break;
    case WizardStep::kDone:
      if (probedButton(wizard.complete() ? "Use this profile now" : "Use this profile now (incomplete)")) edits.use_profile = true;
      break;
  }
  if (wizard.step() != WizardStep::kArm && probedButton("< Back")) edits.back = true;
  if (wizard.step() != WizardStep::kDone) {
    ImGui::SameLine();
    if (probedButton(wizard.phase() == StepPhase::kPassed ? "Next >" : "Skip >")) edits.next = true;
  }
  ImGui::Separator();
  ImGui::SetNextItemWidth(emWidth(10.5f));
  ImGui::InputText("user", state.user, sizeof state.user);
  ImGui::SameLine();
  if (probedButton("Save profile")) edits.save_profile = std::string(state.user);
  for (const std::string& name : view.profiles) {
    if (probedSmallButton(("load " + name).c_str())) edits.load_profile = name;
    ImGui::SameLine();
  }
  ImGui::NewLine();
  if (!view.status.empty()) ImGui::TextWrapped("%s", view.status.c_str());
  probe::text("calibration.status", view.status);
}

}  // namespace armtracker::ui
