#pragma once
// The viewer's status over the 3-D view: a banner that says when the figure is not live, so
// that a frozen last pose is never taken for a live one, and a status bar along the bottom.
//
// The banner sits at the top of the view while the device is lost (with the time since its
// last sample), after the tracking failed (with the reason), while waiting for the first
// sample, and while the tracker waits for a still T-pose, saying what the last window lacked
// ("Hold the arm still ...", "Raise the arm to the side, horizontal (now 40° below)."). Nothing
// is shown while it tracks. The heading badge says whether the magnetometer corrects the heading.
#include <optional>
#include <string>

#include "armtracker/pipeline/pipeline.hpp"
#include "armtracker/ui/mag_trust_monitor.hpp"

namespace armtracker::ui {

struct LinkBanner {
  std::string text;
  bool error = false;  // red (lost, failed); otherwise amber (waiting, hold the T-pose)
};

// status: the newest published state's; seconds_since_sample: since that state's sample
// arrived (nullopt before the first); source and last_error as PipelineStats has them;
// tpose_status and upper_arm_elevation_rad: the newest state's (ArmState), used with
// kInitialising (calibration::tposeWindowReason).
std::optional<LinkBanner> linkBanner(
    pipeline::TrackingStatus status, std::optional<double> seconds_since_sample, const std::string& source,
    const std::string& last_error,
    calibration::TPoseWindowStatus tpose_status = calibration::TPoseWindowStatus::kTooShort,
    double upper_arm_elevation_rad = 0.0);

// Between ImGuiLayer::beginFrame() and endFrame(): the banner centred at the top of the view,
// which spans [0, view_width) of the display; its text is scaled with the display's height.
void drawLinkBanner(const LinkBanner& banner, float view_width, float display_height);

// The status bar along the bottom of the view: the source, the tracking state, the sample
// rate, the link's losses, the frame rate and the newest sample's age when its frame was
// drawn. One line, e.g. "device /dev/ttyACM0 | tracking | 100.0 Hz | link: 0 lost, 0 CRC
// failures | 59 fps | sample age 12 ms".
std::string statusLine(const pipeline::PipelineStats& stats, double frames_per_s, std::optional<double> sample_age_ms);
// Returns the bar's top edge (window coordinates), which the heading badge sits above.
float drawStatusBar(const std::string& line, float view_width, float display_height);

// The heading badge at the lower right of the view, above the status bar: calm while the
// magnetometer corrects the heading ("heading: magnetometer"), amber while the heading is the
// gyro's alone ("heading: gyro only", the reason and the time since the field was last used;
// MagTrustMonitor holds each verdict, so it does not flicker). None before the first sample or
// for a filter that does not report it (MagTrust::kNotReported).
struct HeadingBadge {
  std::string title;   // "heading: magnetometer" or "heading: gyro only"
  std::string detail;  // the reason and how long; "" while in use
  bool gyro_only = false;
};
std::optional<HeadingBadge> headingBadge(const MagTrustReadout& mag);
void drawHeadingBadge(const HeadingBadge& badge, float view_width, float status_bar_top, float display_height);

}  // namespace armtracker::ui
