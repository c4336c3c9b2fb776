// The noise-tuning tab: a slider per filter knob (filter_knobs.hpp), the consistency meter
// and plots of NIS against its χ² band, raw sensors, innovations and (with truth) the error.
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "armtracker/ui/filter_knobs.hpp"
#include "armtracker/ui/panels.hpp"
#include "armtracker/ui/ui_probe.hpp"
#include "widgets.hpp"
#include "plot.hpp"

namespace armtracker::ui {

namespace {

constexpr unsigned kBandColour = IM_COL32(200, 170, 60, 255);
constexpr unsigned kDofColour = IM_COL32(120, 200, 120, 255);

ImU32 meterColour(MeterColour colour, float alpha) {
  const auto a = static_cast<int>(255.0f * alpha);
  switch (colour) {
    case MeterColour::kGreen: return IM_COL32(70, 170, 80, a);
    case MeterColour::kRed: return IM_COL32(210, 70, 60, a);
    case MeterColour::kBlue: return IM_COL32(60, 120, 220, a);
    case MeterColour::kGrey: break;
  }
  return IM_COL32(128, 128, 128, a);
}

// The frame is tinted with the bar's colour too, so a mean far below its dof (a short bar) still
// shows its colour.
void meterRow(const char* label, const tuning::NisWindowStats& stats, int dof) {
  const NisMeter meter = nisMeter(label, stats, dof);
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, meterColour(meter.colour, 1.0f));
  ImGui::PushStyleColor(ImGuiCol_FrameBg, meterColour(meter.colour, 0.4f));
  ImGui::ProgressBar(meter.fill, ImVec2(-1.0f, 0.0f), meter.overlay.c_str());
  probe::item(std::string("meter: ") + label);
  ImGui::PopStyleColor(2);
  probe::text(std::string("tuning.meter.") + label, meter.overlay);
  probe::text(std::string("tuning.meter.") + label + ".text", meter.text);
  ImGui::TextWrapped("%s", meter.text.c_str());
}

// On a log scale: an overconfident filter's NIS runs into the hundreds, an underconfident
// one's into 1e-3, and the band sits between; a linear axis would show only one of them.
void nisPlot(const char* id, const std::vector<pipeline::FilterDiagnosticsSample>& d, bool mag, int dof) {
  std::vector<float> values;
  values.reserve(d.size());
  for (const auto& s : d) {
    const double nis = mag ? s.mag_nis : s.accel_nis;
    values.push_back(std::isfinite(nis) ? static_cast<float>(std::log10(std::max(nis, 1e-6))) : NAN);
  }
  const tuning::ChiSquareBand band = tuning::chiSquareBand95(dof);
  const std::array<detail::ReferenceLine, 3> lines = {
      detail::ReferenceLine{static_cast<float>(std::log10(band.lower)), kBandColour},
      detail::ReferenceLine{static_cast<float>(std::log10(band.upper)), kBandColour},
      detail::ReferenceLine{static_cast<float>(std::log10(dof)), kDofColour}};
  detail::plotSeries(id, values, -4.0f, 3.0f, lines, emWidth(4.7f), IM_COL32(230, 230, 230, 255));
}

void rawPlot(const char* id, const std::vector<pipeline::FilterDiagnosticsSample>& d, int which) {
  std::array<std::vector<float>, 3> xyz;
  for (const auto& s : d) {
    const auto& v = which == 0 ? s.gyro_sensor_rad_s : which == 1 ? s.accel_sensor_mps2 : s.mag_sensor_ut;
    for (std::size_t a = 0; a < 3; ++a) xyz[a].push_back(static_cast<float>(v[a]));
  }
  detail::plotXyz(id, xyz[0], xyz[1], xyz[2], emWidth(7.5f));
}

void errorPlot(const char* id, const char* what, const char* unit, const std::vector<float>& values, float min_top) {
  if (values.empty()) return;
  const float worst = *std::max_element(values.begin(), values.end());
  ImGui::Text("%s: now %.2f %s, max %.2f %s", what, static_cast<double>(values.back()), unit, static_cast<double>(worst), unit);
  detail::plotSeries(id, values, 0.0f, std::max(min_top, worst), {}, emWidth(4.0f), IM_COL32(240, 160, 80, 255));
}

}  // namespace

NisMeter nisMeter(const char* label, const tuning::NisWindowStats& stats, int dof) {
  NisMeter meter;
  char text[200];
  if (stats.verdict == tuning::NisVerdict::kNoData) {
    std::snprintf(text, sizeof text, "%s: no updates (dof %d)", label, dof);
    meter.overlay = text;
    meter.text = "no updates in the window";
    return meter;
  }
  // log10(mean / dof) in [-3, 3] → [0, 1]; 0.5 is a consistent mean. Three decades each way: an
  // overconfident filter's NIS runs into the hundreds, an underconfident one's to 1e-3.
  const double x = std::log10(std::max(stats.mean, 1e-12) / dof);
  meter.fill = static_cast<float>(std::clamp(0.5 + x / 6.0, 0.0, 1.0));
  switch (stats.verdict) {
    case tuning::NisVerdict::kConsistent: meter.colour = MeterColour::kGreen; break;
    case tuning::NisVerdict::kNoiseTooSmall: meter.colour = MeterColour::kRed; break;
    case tuning::NisVerdict::kNoiseTooLarge: meter.colour = MeterColour::kBlue; break;
    case tuning::NisVerdict::kNoData: break;
  }
  std::snprintf(text, sizeof text, "%s: mean %.3g (dof %d)", label, stats.mean, dof);
  meter.overlay = text;
  const char* direction = stats.verdict == tuning::NisVerdict::kNoiseTooSmall   ? "NIS too large: "
                          : stats.verdict == tuning::NisVerdict::kNoiseTooLarge ? "NIS too small: "
                                                                                : "";
  // The numbers on a line of their own: ImGui's wrapping breaks at a '.', which would split one.
  std::snprintf(text, sizeof text, "%s%s\nmean/dof %.3g, %.3g%% inside the 95%% band [%.3g, %.3g]", direction,
                tuning::nisVerdictText(stats.verdict), stats.mean_over_dof, 100.0 * stats.fraction_inside, stats.band.lower,
                stats.band.upper);
  meter.text = text;
  return meter;
}

void drawNoisePanel(const FilterView& view, FilterEdits& edits, NoisePanelState& state) {
  ImGui::TextWrapped("Filter: %s   config v%llu (applied v%llu)", view.filter_name.c_str(),
              static_cast<unsigned long long>(view.submitted_version), static_cast<unsigned long long>(view.applied_version));
  probe::number("tuning.submitted_version", static_cast<double>(view.submitted_version));
  probe::number("tuning.applied_version", static_cast<double>(view.applied_version));
  if (view.filter_name == "robust") {
    ImGui::TextWrapped("Consistency, mean NIS over the last %.3g s (should equal its dof; red: too large, blue: too small):",
                       tuning::kNisWindow_s);
    meterRow("accel", view.accel_nis, 2);
    meterRow("mag", view.mag_nis, 1);
  } else if (view.filter_name == "paper") {
    ImGui::TextWrapped("Joint NIS of eq. (4): dof = rows used (9 with every sensor).");
  }
  static constexpr const char* kPlots[] = {"NIS", "raw gyro (rad/s)", "raw accel (m/s^2)", "raw mag (uT)",
                                           "heading innovation (rad)", "error vs truth"};
  probedCombo("plot", &state.plot, kPlots, IM_ARRAYSIZE(kPlots));
  probe::text("tuning.plot", kPlots[std::clamp(state.plot, 0, static_cast<int>(IM_ARRAYSIZE(kPlots)) - 1)]);
  switch (state.plot) {
    case 0:
      ImGui::TextWrapped("%s", "accel NIS (log10, 1e-4..1e3), chi2(2) 95% band, dof");
      nisPlot("##accel_nis", view.diagnostics, false, 2);
      ImGui::TextWrapped("%s", "mag NIS (log10), chi2(1) 95% band, dof");
      nisPlot("##mag_nis", view.diagnostics, true, 1);
      break;
    case 1:
    case 2:
    case 3: rawPlot("##raw", view.diagnostics, state.plot - 1); break;
    case 4: {
      std::vector<float> values;
      for (const auto& s : view.diagnostics) values.push_back(static_cast<float>(s.heading_innovation_rad));
      const std::array<detail::ReferenceLine, 1> zero = {detail::ReferenceLine{0.0f, kDofColour}};
      detail::plotSeries("##heading", values, -0.5f, 0.5f, zero, emWidth(7.5f), IM_COL32(230, 230, 230, 255));
      break;
    }
    default:
      probe::text("tuning.truth", view.orientation_error_deg.empty() ? "no" : "yes");
      if (view.orientation_error_deg.empty()) {
        ImGui::TextDisabled("no ground truth in this source");
        break;
      }
      errorPlot("##orientation_error", "upper-arm orientation error", "deg", view.orientation_error_deg, 5.0f);
      errorPlot("##wrist_error", "wrist position error", "cm", view.wrist_error_cm, 10.0f);
      break;
  }
  ImGui::Separator();
  // Sliders edit a copy; any change submits the whole config, which the worker applies
  // between two samples.
  FilterConfig config = view.config;
  bool changed = false;
  const std::string prefix = view.filter_name + ".";
  for (const FilterKnob& knob : filterKnobs()) {
    if (knob.key.substr(0, prefix.size()) != prefix) continue;
    double& value = knob.field(config);
    // The name and unit on a line of their own (wrapped), the slider the panel's width below:
    // a label beside a slider is cut off at the panel's edge.
    const std::string label = std::string(knob.label) + (knob.unit.empty() ? "" : " [" + std::string(knob.unit) + "]");
    ImGui::TextWrapped("%s", label.c_str());
    ImGui::SetNextItemWidth(-1.0f);
    changed |= ImGui::SliderScalar(("##" + std::string(knob.key)).c_str(), ImGuiDataType_Double, &value, &knob.min, &knob.max,
                                   "%.4g", knob.log_scale ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
    probe::item(label);
  }
  if (changed) edits.submit = config;
  if (probedButton("Defaults")) edits.reset_defaults = true;
  ImGui::SameLine();
  ImGui::BeginDisabled(!view.auto_tune_available);
  if (probedButton("Auto-tune")) edits.auto_tune = true;
  // The button says what it runs on; a greyed one says why.
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    const std::string why =
        view.auto_tune_available ? "Fits the robust filter's noises to " + view.auto_tune_on + " by NIS consistency (no truth used)."
        : view.filter_name != "robust" ? "Auto-tune fits the robust filter's noises: choose the robust filter first."
                                       : "Auto-tune needs a running source (Device tab), one run at a time.";
    ImGui::SetTooltip("%s", why.c_str());
    probe::text("tooltip", why);
  }
  ImGui::EndDisabled();
  ImGui::SetNextItemWidth(emWidth(10.5f));
  ImGui::InputText("##preset", state.preset, sizeof state.preset);
  ImGui::SameLine();
  if (probedButton("Save preset")) edits.save_preset = std::string(state.preset);
  for (const std::string& name : view.presets) {
    ImGui::SameLine();
    if (probedSmallButton(name.c_str())) edits.load_preset = name;
  }
  if (!view.status.empty()) ImGui::TextWrapped("%s", view.status.c_str());
  probe::text("tuning.status", view.status);
  probe::text("tuning.auto_tune", view.auto_tune_available ? "available" : "unavailable");
}

}  // namespace armtracker::ui
