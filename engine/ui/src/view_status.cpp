#include "armtracker/ui/view_status.hpp"

#include <imgui.h>

#include "armtracker/ui/ui_probe.hpp"
#include "widgets.hpp"

#include <algorithm>
#include <cstdio>

namespace armtracker::ui {

std::optional<LinkBanner> linkBanner(pipeline::TrackingStatus status, std::optional<double> seconds_since_sample,
                                     const std::string& source, const std::string& last_error,
                                     calibration::TPoseWindowStatus tpose_status, double upper_arm_elevation_rad) {
  const std::string from = source.empty() ? "" : " from " + source;
  char text[512];
  switch (status) {
    case pipeline::TrackingStatus::kTracking: return std::nullopt;
    case pipeline::TrackingStatus::kLinkLost:
      if (seconds_since_sample) {
        std::snprintf(text, sizeof text, "LINK LOST: no sample%s for %.1f s. The figure shows the last pose.", from.c_str(),
                      *seconds_since_sample);
      } else {
        std::snprintf(text, sizeof text, "LINK LOST: no sample%s. The figure shows the last pose.", from.c_str());
      }
      return LinkBanner{text, true};
    case pipeline::TrackingStatus::kFailed:
      return LinkBanner{"TRACKING FAILED" + (last_error.empty() ? std::string(".") : ": " + last_error) +
                            " Reconnect from the Device tab.",
                        true};
    case pipeline::TrackingStatus::kNoData: return LinkBanner{"Waiting for the first sample" + from + "...", false};
    case pipeline::TrackingStatus::kInitialising: {
      // kOk here is a state published before the tracker said why it waits: the general text.
      const std::string reason = calibration::tposeWindowReason(tpose_status, upper_arm_elevation_rad);
      return LinkBanner{reason.empty() ? "Hold still in the T-pose: the tracker is measuring it." : reason, false};
    }
  }
  return std::nullopt;
}

void drawLinkBanner(const LinkBanner& banner, float view_width, float display_height) {
  const ImVec4 colour = banner.error ? ImVec4(0.75f, 0.12f, 0.1f, 0.92f) : ImVec4(0.7f, 0.5f, 0.05f, 0.88f);
  ImGui::SetNextWindowPos(ImVec2(view_width * 0.5f, 12.0f), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f), ImVec2(std::max(200.0f, view_width - 24.0f), display_height));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, colour);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 1.0f, 1.0f, 1.0f));
  if (ImGui::Begin("##link_banner", nullptr, kOverlayWindowFlags)) {
    // Legible from a distance: larger than the panels' text, growing with the display.
    ImGui::SetWindowFontScale(std::clamp(display_height / 600.0f, 1.2f, 2.5f));
    ImGui::PushTextWrapPos(std::max(200.0f, view_width - 48.0f));
    ImGui::TextUnformatted(banner.text.c_str());
    ImGui::PopTextWrapPos();
    const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    probe::rect("banner", at.x, at.y, at.x + size.x, at.y + size.y);
  }
  ImGui::End();
  ImGui::PopStyleColor(2);
}

std::string statusLine(const pipeline::PipelineStats& stats, double frames_per_s, std::optional<double> sample_age_ms) {
  char text[512];
  const int n = std::snprintf(text, sizeof text, "%s | %s | %.1f Hz | link: %s, %llu lost, %llu CRC failures | %.0f fps",
                              stats.source.empty() ? "no source" : stats.source.c_str(),
                              pipeline::trackingStatusName(stats.status), stats.sample_rate_hz,
                              stats.link.connected ? "connected" : "not connected",
                              static_cast<unsigned long long>(stats.link.lost_frames),
                              static_cast<unsigned long long>(stats.link.crc_failures), frames_per_s);
  std::string line(text, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof text) - 1)));
  if (sample_age_ms) {
    std::snprintf(text, sizeof text, " | sample age %.0f ms", *sample_age_ms);
    line += text;
  }
  return line;
}

float drawStatusBar(const std::string& line, float view_width, float display_height) {
  // Anchored at the bottom left, the view's width, as tall as its text: on a narrow view the
  // line wraps instead of running under the panels.
  ImGui::SetNextWindowPos(ImVec2(0.0f, display_height), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(view_width, 0.0f), ImVec2(view_width, display_height));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.08f, 0.08f, 0.09f, 0.85f));
  if (ImGui::Begin("##status_bar", nullptr, kOverlayWindowFlags)) {
    ImGui::SetWindowFontScale(std::clamp(display_height / 720.0f, 1.0f, 2.0f));
    ImGui::PushTextWrapPos(0.0f);  // wrap at the window's edge
    ImGui::TextUnformatted(line.c_str());
    ImGui::PopTextWrapPos();
  }
  const float top = ImGui::GetWindowPos().y;
  ImGui::End();
  ImGui::PopStyleColor();
  return top;
}

std::optional<HeadingBadge> headingBadge(const MagTrustReadout& mag) {
  if (mag.samples == 0 || mag.shown == MagTrust::kNotReported) return std::nullopt;
  if (!headingFromGyroOnly(mag.shown)) return HeadingBadge{"heading: magnetometer", "", false};
  char text[160];
  if (mag.since_used_s) {
    std::snprintf(text, sizeof text, "%s, field last used %.1f s ago", std::string(magTrustText(mag.shown)).c_str(),
                  *mag.since_used_s);
  } else {
    std::snprintf(text, sizeof text, "%s, field not used yet", std::string(magTrustText(mag.shown)).c_str());
  }
  return HeadingBadge{"heading: gyro only", text, true};
}

void drawHeadingBadge(const HeadingBadge& badge, float view_width, float status_bar_top, float display_height) {
  // Legible from a distance, as the banner (same scale): the title larger than the reason.
  const float scale = std::clamp(display_height / 600.0f, 1.2f, 2.5f);
  const float margin = 0.015f * display_height;
  const ImVec4 background = badge.gyro_only ? ImVec4(0.78f, 0.52f, 0.05f, 0.92f) : ImVec4(0.08f, 0.08f, 0.09f, 0.72f);
  const ImVec4 text = badge.gyro_only ? ImVec4(1.0f, 1.0f, 1.0f, 1.0f) : ImVec4(0.75f, 0.8f, 0.85f, 1.0f);
  ImGui::SetNextWindowPos(ImVec2(view_width - margin, status_bar_top - margin), ImGuiCond_Always, ImVec2(1.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f), ImVec2(std::max(120.0f, view_width * 0.6f), display_height));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, background);
  ImGui::PushStyleColor(ImGuiCol_Text, text);
  if (ImGui::Begin("##heading_badge", nullptr, kOverlayWindowFlags)) {
    // A compass: a ring with its needle, struck through while the field is not used.
    ImGui::SetWindowFontScale(scale);
    const float size = ImGui::GetTextLineHeight();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 centre(at.x + 0.5f * size, at.y + 0.5f * size);
    const ImU32 ink = ImGui::GetColorU32(text);
    draw->AddCircle(centre, 0.42f * size, ink, 24, 0.08f * size);
    draw->AddTriangleFilled(ImVec2(centre.x, centre.y - 0.36f * size), ImVec2(centre.x - 0.12f * size, centre.y),
                            ImVec2(centre.x + 0.12f * size, centre.y), ink);
    if (badge.gyro_only) {
      draw->AddLine(ImVec2(centre.x - 0.4f * size, centre.y + 0.4f * size), ImVec2(centre.x + 0.4f * size, centre.y - 0.4f * size),
                    ink, 0.1f * size);
    }
    ImGui::Dummy(ImVec2(size, size));
    ImGui::SameLine();
    ImGui::TextUnformatted(badge.title.c_str());
    if (!badge.detail.empty()) {
      ImGui::SetWindowFontScale(0.75f * scale);
      ImGui::TextUnformatted(badge.detail.c_str());
    }
    const ImVec2 pos = ImGui::GetWindowPos(), extent = ImGui::GetWindowSize();
    probe::rect("heading badge", pos.x, pos.y, pos.x + extent.x, pos.y + extent.y);
  }
  ImGui::End();
  ImGui::PopStyleColor(2);
}

}  // namespace armtracker::ui
