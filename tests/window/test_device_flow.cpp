// A device in the real window: the Device tab names what runs, a device that stops is a red
// overlay on the view that counts the time since its last sample, and Disconnect says so.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "window_test_support.hpp"

namespace armtracker::test {
namespace {

// The seconds in "LINK LOST: no sample from ... for 3.2 s. ..."; negative when absent.
double secondsSinceSample(const std::string& banner) {
  const std::size_t at = banner.find(" for ");
  double s = -1.0;
  if (at == std::string::npos || std::sscanf(banner.c_str() + at, " for %lf s", &s) != 1) return -1.0;
  return s;
}

}  // namespace

TEST_CASE("window: a device that stops gets a red LINK LOST overlay counting the seconds, the Device tab names it, Disconnect") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  const auto tty = dir / "tty";
  // A virtual tracker that streams for 5 s and stops, as an unplugged dongle does.
  REQUIRE(std::system((std::string(ARMTRACKER_EXE) + " virtual-device --seconds 5 --link " + tty.string() + " > " +
                       (dir / "vd.log").string() + " 2>&1 &").c_str()) == 0);
  for (int i = 0; i < 100 && !std::filesystem::exists(tty); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  REQUIRE(std::filesystem::exists(tty));
  RealWindow w(dir / "", "--device " + tty.string() + " --seconds 180");
  INFO(w.log());
  w.click("Device");
  // The source list shows what runs (a device given on the command line), not "simulator".
  CHECK(w.waitForText("device.kind", "serial port", 5.0));
  CHECK(w.waitForText("device.source", tty.string(), 5.0));

  REQUIRE(w.waitForText("banner", "LINK LOST", 30.0));
  const double first_s = secondsSinceSample(w.text("banner"));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const std::string later = w.text("banner");
  INFO(later);
  const double later_s = secondsSinceSample(later);
  CHECK(first_s >= 0.0);
  CHECK(later_s - first_s == doctest::Approx(2.0).epsilon(0.35));
  CHECK(w.text("status").find("link lost") != std::string::npos);
  const auto shot = w.screenshot("lost.png");
  const auto banner = w.item("banner");
  CHECK(banner[2] <= w.number("view.width") + 1.0);  // over the view, not the panels
  const Rgb colour = RealWindow::meanColour(shot, static_cast<int>(banner[0]), static_cast<int>(banner[1]),
                                            static_cast<int>(banner[2] - banner[0]), static_cast<int>(banner[3] - banner[1]));
  INFO("banner mean rgb " << colour.r << " " << colour.g << " " << colour.b);
  CHECK(colour.r > colour.g + 0.25);

  w.click("Disconnect");
  CHECK(w.waitForText("banner", "DISCONNECTED", 5.0));
  CHECK(w.close() == 0);
}

}  // namespace armtracker::test
