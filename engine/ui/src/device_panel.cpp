// The device tab (source, connect / disconnect, link statistics) and the recording tab
// (record / stop, replay speed, pause and seek).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <cstring>

#include "armtracker/ui/panels.hpp"
#include "armtracker/ui/ui_probe.hpp"
#include "widgets.hpp"

namespace armtracker::ui {

namespace {

const ImVec4 kFailureColour(0.95f, 0.35f, 0.3f, 1.0f);
const ImVec4 kOkColour(0.45f, 0.85f, 0.45f, 1.0f);

// A UM7 connected directly: its setup (firmware, what it broadcasts, or why the setup failed)
// and its health flags, raised ones in red.
void drawUm7Status(const device::Um7Status& u) {
  ImGui::Separator();
  ImGui::TextUnformatted("UM7");
  const ImVec4 state_colour = u.state == "failed" ? kFailureColour : u.state == "configured" ? kOkColour : ImGui::GetStyleColorVec4(ImGuiCol_Text);
  ImGui::TextColored(state_colour, "%s", u.state.c_str());
  ImGui::SameLine();
  ImGui::TextWrapped("%s", u.setup.c_str());
  if (!u.health) {
    ImGui::TextDisabled("health: not reported (CREG_COM_RATES6 health rate 0?)");
  } else {
    const std::string health = u.health->describe();
    ImGui::TextColored(health == "ok" ? kOkColour : kFailureColour, "health: %s", health.c_str());
  }
  ImGui::Text("%llu health packets, %llu setup resends", static_cast<unsigned long long>(u.health_packets),
              static_cast<unsigned long long>(u.setup_resends));
  ImGui::Text("torn readings %llu, incomplete samples %llu, without magnetometer %llu",
              static_cast<unsigned long long>(u.torn_readings), static_cast<unsigned long long>(u.incomplete_samples),
              static_cast<unsigned long long>(u.mag_missing));
  if (u.processed_samples > 0) {
    ImGui::Text("%llu samples from the processed registers", static_cast<unsigned long long>(u.processed_samples));
  }
}

const ImVec4 kAmberColour(1.0f, 0.72f, 0.2f, 1.0f);

// The heading: the upper arm's heading in G, the yaw reset, and why the magnetometer is or is
// not trusted (docs/viewer.md, "The heading").
void drawHeading(const HeadingView& h, DeviceEdits& edits) {
  ImGui::Separator();
  ImGui::TextUnformatted("Heading");
  if (h.tracking) {
    ImGui::Text("upper arm heading in G: %+.1f deg", h.heading_deg);
    probe::number("heading.deg", h.heading_deg);
  } else {
    ImGui::TextDisabled("upper arm heading: not tracking yet");
    probe::number("heading.deg", std::nan(""));
  }
  ImGui::BeginDisabled(!h.tracking);
  if (probedButton("Yaw reset (arm in T-pose)")) edits.yaw_reset = true;
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("With the arm in the T-pose: turns G about the vertical so the heading is the T-pose's again "
                      "(key Y); tilt and calibration are kept, a recording records it");
  }
  const std::string reset = yawResetStatus(h);
  ImGui::TextUnformatted(reset.c_str());
  probe::text("heading.reset", reset);
  const std::string line = magnetometerLine(h.mag);
  // Wrapped: the longest reason with its two durations is wider than a narrow column.
  ImGui::PushStyleColor(ImGuiCol_Text,
                        headingFromGyroOnly(h.mag.shown) ? kAmberColour : ImGui::GetStyleColorVec4(ImGuiCol_Text));
  ImGui::TextWrapped("%s", line.c_str());
  ImGui::PopStyleColor();
  probe::text("mag.line", line);
  probe::text("mag.trust", std::string(magTrustText(h.mag.shown)));
  if (h.mag.samples > 0) {
    ImGui::Text("disturbed samples: %llu of %llu (%.1f %%)", static_cast<unsigned long long>(h.mag.distrusted_samples),
                static_cast<unsigned long long>(h.mag.samples),
                100.0 * static_cast<double>(h.mag.distrusted_samples) / static_cast<double>(h.mag.samples));
  }
  probe::number("mag.distrusted_samples", static_cast<double>(h.mag.distrusted_samples));
}

}  // namespace

std::string magnetometerLine(const MagTrustReadout& mag) {
  char text[160];
  if (mag.samples == 0) return "magnetometer: no sample yet";
  if (mag.shown == MagTrust::kUsed || mag.shown == MagTrust::kNotReported) {
    std::snprintf(text, sizeof text, "magnetometer: %s", std::string(magTrustText(mag.shown)).c_str());
  } else if (mag.since_used_s) {
    std::snprintf(text, sizeof text, "magnetometer: %s for %.1f s (last used %.1f s ago)",
                  std::string(magTrustText(mag.shown)).c_str(), mag.shown_for_s, *mag.since_used_s);
  } else {
    std::snprintf(text, sizeof text, "magnetometer: %s for %.1f s (not used in this run)",
                  std::string(magTrustText(mag.shown)).c_str(), mag.shown_for_s);
  }
  return text;
}

std::string yawResetStatus(const HeadingView& heading) {
  if (heading.yaw_resets == 0) return "no yaw reset in this run";
  char text[128];
  std::snprintf(text, sizeof text, "heading reset %llu time%s, last at t = %.2f s",
                static_cast<unsigned long long>(heading.yaw_resets), heading.yaw_resets == 1 ? "" : "s",
                heading.last_yaw_reset_t_s);
  return text;
}

void syncDevicePanel(const DeviceView& view, DevicePanelState& state) {
  if (state.shown_connect == view.connects) return;
  state.shown_connect = view.connects;
  const SourceRequest& s = view.source;
  state.kind = static_cast<int>(s.kind);
  state.protocol = s.device.protocol == device::WireProtocol::kUm7 ? 1 : 0;
  if (s.kind == SourceKind::kReplay) std::snprintf(state.replay_file, sizeof state.replay_file, "%s", s.path.c_str());
  for (std::size_t i = 0; i < view.ports.size(); ++i) {
    if (view.ports[i] == s.path) state.port = static_cast<int>(i);
  }
  const device::um7::ConfigParams& u = s.device.um7_setup;
  state.um7_broadcast = u.broadcast ? static_cast<int>(*u.broadcast) : 4;
  state.um7_rate_hz = u.rate_hz;
  state.um7_baud = 0;
  for (std::size_t i = 0; i < std::size(kUm7Bauds); ++i) {
    if (u.baud && *u.baud == kUm7Bauds[i]) state.um7_baud = static_cast<int>(i) + 1;
  }
}

SourceRequest deviceRequest(const DeviceView& view, const DevicePanelState& state) {
  SourceRequest request;
  request.kind = static_cast<SourceKind>(state.kind);
  if (request.kind == SourceKind::kSerial && !view.ports.empty()) {
    request.path = view.ports[static_cast<std::size_t>(std::clamp(state.port, 0, static_cast<int>(view.ports.size()) - 1))];
  } else if (request.kind == SourceKind::kReplay) {
    request.path = state.replay_file;
  }
  request.device.protocol = state.protocol == 1 ? device::WireProtocol::kUm7 : device::WireProtocol::kTrackerLink;
  device::um7::ConfigParams& u = request.device.um7_setup;
  u.broadcast.reset();
  if (state.um7_broadcast >= 0 && state.um7_broadcast < 4) u.broadcast = static_cast<device::um7::Broadcast>(state.um7_broadcast);
  u.rate_hz = static_cast<std::uint8_t>(std::clamp(state.um7_rate_hz, 1, 255));
  if (state.um7_baud >= 1 && state.um7_baud <= static_cast<int>(std::size(kUm7Bauds))) u.baud = kUm7Bauds[state.um7_baud - 1];
  return request;
}

void drawDevicePanel(const DeviceView& view, DeviceEdits& edits, DevicePanelState& state) {
  syncDevicePanel(view, state);
  static constexpr const char* kKinds[] = {"simulator", "serial port", "virtual device", "replay file"};
  probedCombo("source", &state.kind, kKinds, IM_ARRAYSIZE(kKinds));
  const auto kind = static_cast<SourceKind>(state.kind);
  probe::text("device.kind", kKinds[std::clamp(state.kind, 0, static_cast<int>(IM_ARRAYSIZE(kKinds)) - 1)]);
  if (kind == SourceKind::kSerial) {
    if (view.ports.empty()) {
      ImGui::TextDisabled("no serial ports found (/dev/serial/by-id, ttyACM*, ttyUSB*)");
    } else {
      state.port = std::min(state.port, static_cast<int>(view.ports.size()) - 1);
      if (ImGui::BeginCombo("port", view.ports[static_cast<std::size_t>(state.port)].c_str())) {
        for (std::size_t i = 0; i < view.ports.size(); ++i) {
          if (ImGui::Selectable(view.ports[i].c_str(), static_cast<int>(i) == state.port)) state.port = static_cast<int>(i);
        }
        ImGui::EndCombo();
      }
    }
    ImGui::SameLine();
    if (probedSmallButton("rescan")) edits.rescan_ports = true;
  } else if (kind == SourceKind::kReplay) {
    ImGui::InputText("file", state.replay_file, sizeof state.replay_file);
    probe::item("file");
  }
  if (kind == SourceKind::kSerial || kind == SourceKind::kVirtualDevice) {
    static constexpr const char* kProtocols[] = {"tracker link (Wixel dongle)", "UM7 connected directly"};
    probedCombo("protocol", &state.protocol, kProtocols, IM_ARRAYSIZE(kProtocols));
    if (state.protocol == 1) {
      static constexpr const char* kForms[] = {"all-raw", "raw", "processed", "all-processed", "keep the UM7's rates"};
      probedCombo("UM7 broadcast", &state.um7_broadcast, kForms, IM_ARRAYSIZE(kForms));
      ImGui::BeginDisabled(state.um7_broadcast == 4);
      ImGui::SliderInt("UM7 rate [Hz]", &state.um7_rate_hz, 1, 255, "%d", ImGuiSliderFlags_AlwaysClamp);
      ImGui::EndDisabled();
      static constexpr const char* kBauds[] = {"stay at 115200", "9600", "19200", "38400", "57600", "115200", "230400", "460800", "921600"};
      probedCombo("UM7 baud", &state.um7_baud, kBauds, IM_ARRAYSIZE(kBauds));
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("switches the UM7 and the port at each connect (CREG_COM_SETTINGS)");
    }
  }
  const SourceRequest request = deviceRequest(view, state);
  const bool can_connect = !(kind == SourceKind::kSerial && request.path.empty()) &&
                           !(kind == SourceKind::kReplay && request.path.empty());
  ImGui::BeginDisabled(!can_connect);
  if (probedButton(view.running ? "Reconnect" : "Connect")) edits.connect = request;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!view.running);
  if (probedButton("Disconnect")) edits.disconnect = true;
  ImGui::EndDisabled();
  if (!view.error.empty()) ImGui::TextColored(kFailureColour, "%s", view.error.c_str());
  probe::text("device.error", view.error);
  probe::text("device.source", view.stats.source);
  probe::text("device.status", pipeline::trackingStatusName(view.stats.status));
  drawHeading(view.heading, edits);
  ImGui::Separator();
  const pipeline::PipelineStats& s = view.stats;
  ImGui::Text("source: %s", s.source.empty() ? "(none)" : s.source.c_str());
  ImGui::Text("status: %s   %.1f Hz   %llu samples", pipeline::trackingStatusName(s.status), s.sample_rate_hz,
              static_cast<unsigned long long>(s.samples));
  ImGui::Text("latency p50 %.0f us, p99 %.0f us", s.latency_p50_us, s.latency_p99_us);
  if (ImGui::BeginTable("link", 2, ImGuiTableFlags_BordersInnerV)) {
    const auto row = [](const char* name, std::uint64_t value) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(name);
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%llu", static_cast<unsigned long long>(value));
    };
    row("frames ok", s.link.frames_ok);
    row("lost frames", s.link.lost_frames);
    row("CRC failures", s.link.crc_failures);
    row("framing errors", s.link.framing_errors);
    row("implausible", s.link.implausible);
    row("resyncs", s.link.resyncs);
    row("reconnects", s.link.reconnects);
    row("rejected readings", s.rejected_readings);
    row("worker restarts", s.worker_restarts);
    ImGui::EndTable();
  }
  if (!s.last_error.empty()) ImGui::TextWrapped("last error: %s", s.last_error.c_str());
  if (s.link.um7) drawUm7Status(*s.link.um7);
}

void drawRecordingPanel(const RecordingView& view, RecordingEdits& edits, RecordingPanelState& state) {
  ImGui::TextUnformatted("Record");
  ImGui::BeginDisabled(!view.recorder_available || view.recording);
  // The whole name is selected on a click, so typing replaces it instead of appending to it.
  ImGui::InputText("file##rec", state.file, sizeof state.file, ImGuiInputTextFlags_AutoSelectAll);
  probe::item("recording file");
  ImGui::EndDisabled();
  if (!view.recorder_available) {
    ImGui::TextDisabled("no recorder in this build");
  } else if (!view.recording) {
    if (probedButton("Record") && std::strlen(state.file) > 0) edits.start_recording = std::string(state.file);
  } else {
    if (probedButton("Stop")) edits.stop_recording = true;
    ImGui::SameLine();
    ImGui::Text("recording %s: %.1f s", view.file.c_str(), view.recorded_s);
  }
  if (!view.status.empty()) {
    if (view.status_is_error) ImGui::PushStyleColor(ImGuiCol_Text, kFailureColour);
    ImGui::TextWrapped("%s", view.status.c_str());
    probe::item("recording status");
    if (view.status_is_error) ImGui::PopStyleColor();
  }
  probe::text("recording.status", view.status);
  probe::text("recording.error", view.status_is_error ? "yes" : "no");
  probe::text("recording.active", view.recording ? "yes" : "no");
  ImGui::Separator();
  ImGui::TextUnformatted("Replay");
  if (!view.replay) {
    ImGui::TextDisabled("the source is not a replay");
    return;
  }
  const ReplayView& r = *view.replay;
  if (probedButton(r.paused ? "Play" : "Pause")) edits.paused = !r.paused;
  ImGui::SameLine();
  if (probedButton("|<")) edits.seek_s = 0.0;
  double speed = r.speed;
  static constexpr double kMinSpeed = 0.05, kMaxSpeed = 100.0;
  if (ImGui::SliderScalar("speed", ImGuiDataType_Double, &speed, &kMinSpeed, &kMaxSpeed, "%.2fx", ImGuiSliderFlags_Logarithmic)) {
    edits.speed = speed;
  }
  double position = state.seek_drag_s.value_or(r.position_s);
  const double zero = 0.0, duration = std::max(r.duration_s, 1e-3);
  // Seek on release, so dragging does not restart the replay at every frame; meanwhile the
  // slider shows the dragged value, not the replay's moving position.
  // The whole column's width, its name above it: the longer the slider, the finer the seek.
  ImGui::TextUnformatted("position [s]");
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::SliderScalar("##position", ImGuiDataType_Double, &position, &zero, &duration, "%.1f", ImGuiSliderFlags_AlwaysClamp);
  probe::item("position [s]");
  if (ImGui::IsItemActive()) state.seek_drag_s = position;
  if (ImGui::IsItemDeactivated()) {
    if (ImGui::IsItemDeactivatedAfterEdit() && state.seek_drag_s) edits.seek_s = *state.seek_drag_s;
    state.seek_drag_s.reset();
  }
  ImGui::Text("%.1f / %.1f s", r.position_s, r.duration_s);
  probe::number("replay.position_s", r.position_s);
  probe::number("replay.duration_s", r.duration_s);
  probe::text("replay.paused", r.paused ? "yes" : "no");
}

}  // namespace armtracker::ui
