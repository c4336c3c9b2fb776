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

void drawStatusBar(const std::string& line, float view_width, float display_height) {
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
  ImGui::End();
  ImGui::PopStyleColor();
}

}  // namespace armtracker::ui
