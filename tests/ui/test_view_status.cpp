// The viewer's status words: the banner's for each tracking state (nothing while tracking; the
// time since the last sample while the link is lost; the reason after a failure) and the
// status bar's line.
#include <doctest/doctest.h>

#include "armtracker/ui/view_status.hpp"

namespace armtracker {

TEST_CASE("link banner: silent while tracking, red with the time while lost, the reason when failed") {
  using pipeline::TrackingStatus;
  CHECK_FALSE(ui::linkBanner(TrackingStatus::kTracking, 0.01, "device /dev/ttyACM0", "").has_value());
  const auto lost = ui::linkBanner(TrackingStatus::kLinkLost, 3.24, "device /dev/ttyACM0", "");
  REQUIRE(lost);
  CHECK(lost->error);
  CHECK(lost->text == "LINK LOST: no sample from device /dev/ttyACM0 for 3.2 s. The figure shows the last pose.");
  const auto failed = ui::linkBanner(TrackingStatus::kFailed, 9.0, "device /dev/ttyACM0",
                                     "opening the source: /dev/ttyACM0: open failed: No such file or directory");
  REQUIRE(failed);
  CHECK(failed->error);
  CHECK(failed->text.find("TRACKING FAILED: opening the source: /dev/ttyACM0: open failed") == 0);
  const auto waiting = ui::linkBanner(TrackingStatus::kNoData, std::nullopt, "device /dev/ttyACM0", "");
  REQUIRE(waiting);
  CHECK_FALSE(waiting->error);
  CHECK(waiting->text == "Waiting for the first sample from device /dev/ttyACM0...");
  const auto tpose = ui::linkBanner(TrackingStatus::kInitialising, 0.01, "simulator", "");
  REQUIRE(tpose);
  CHECK_FALSE(tpose->error);
  CHECK(tpose->text.find("T-pose") != std::string::npos);
}

TEST_CASE("link banner: while waiting for the T-pose it says what is wrong with the arm") {
  using pipeline::TrackingStatus;
  using calibration::TPoseWindowStatus;
  // The window still filling: the general words.
  const auto measuring = ui::linkBanner(TrackingStatus::kInitialising, 0.01, "simulator", "", TPoseWindowStatus::kTooShort);
  REQUIRE(measuring);
  CHECK(measuring->text == "Hold still in the T-pose: the tracker is measuring it.");
  const auto moving = ui::linkBanner(TrackingStatus::kInitialising, 0.01, "simulator", "", TPoseWindowStatus::kMoving);
  REQUIRE(moving);
  CHECK_FALSE(moving->error);
  CHECK(moving->text == "Hold the arm still in the T-pose: it is moving.");
  const auto low = ui::linkBanner(TrackingStatus::kInitialising, 0.01, "simulator", "", TPoseWindowStatus::kNotHorizontal,
                                  -40.2 * kRadPerDeg);
  REQUIRE(low);
  CHECK(low->text == "Raise the arm to the side, horizontal (now 40° below).");
  const auto high = ui::linkBanner(TrackingStatus::kInitialising, 0.01, "simulator", "", TPoseWindowStatus::kNotHorizontal,
                                   31.0 * kRadPerDeg);
  REQUIRE(high);
  CHECK(high->text == "Lower the arm to the side, horizontal (now 31° above).");
  // The reason is for kInitialising only: a lost link says so whatever the last window was.
  const auto lost = ui::linkBanner(TrackingStatus::kLinkLost, 1.0, "simulator", "", TPoseWindowStatus::kMoving);
  REQUIRE(lost);
  CHECK(lost->text.find("LINK LOST") == 0);
}

TEST_CASE("status bar: source, state, rate, link, frame rate and the sample's age in one line") {
  pipeline::PipelineStats st;
  st.source = "device /dev/ttyACM0";
  st.status = pipeline::TrackingStatus::kTracking;
  st.sample_rate_hz = 99.96;
  st.link.connected = true;
  st.link.lost_frames = 3;
  st.link.crc_failures = 1;
  CHECK(ui::statusLine(st, 59.6, 12.4) ==
        "device /dev/ttyACM0 | tracking | 100.0 Hz | link: connected, 3 lost, 1 CRC failures | 60 fps | sample age 12 ms");
  st.link.connected = false;
  st.status = pipeline::TrackingStatus::kLinkLost;
  CHECK(ui::statusLine(st, 30.0, std::nullopt).find("link lost | 100.0 Hz | link: not connected") != std::string::npos);
  CHECK(ui::statusLine(pipeline::PipelineStats{}, 0.0, std::nullopt).rfind("no source | ", 0) == 0);
}

}  // namespace armtracker
