// The heading in the real window (docs/viewer.md, "The heading"): the Device tab's yaw reset,
// by its button and by the Y key, and the heading badge over the view, which turns amber while a
// magnetic disturbance makes the filter distrust the magnetometer and calm again after it.
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "window_test_support.hpp"

namespace armtracker::test {

TEST_CASE("window: Yaw reset by the Device tab's button and by Y re-aligns the heading, and the tab says so") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  RealWindow w(dir / "", "--seconds 120");
  INFO(w.log());
  w.click("Device");
  REQUIRE(w.waitForText("device.status", "tracking", 15.0));
  CHECK(w.text("heading.reset") == "no yaw reset in this run");
  // The simulator's reach after its 5 s T-pose turns the arm: the readout follows it.
  REQUIRE(w.waitFor([](const nlohmann::json& p) { return std::abs(p["texts"].value("heading.deg", 0.0)) > 10.0; }, 15.0));
  w.click("Yaw reset (arm in T-pose)");
  CHECK(w.waitForText("heading.reset", "heading reset 1 time, last at t = ", 5.0));
  w.moveTo(10, 10);  // over the view, so the key goes to the viewer and not to a widget
  w.key("y");
  CHECK(w.waitForText("heading.reset", "heading reset 2 times", 5.0));
  CHECK(std::isfinite(w.number("heading.deg")));
  CHECK(w.close() == 0);
}

TEST_CASE("window: a 60 uT disturbance from 3 s to 6 s turns the heading badge amber with the reason, then calm") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  // Tracking starts at 2 s; a 60 µT field fails today's strength test for sure.
  const auto params = dir.write("disturbed.txt", "mag_disturbance = 3 3 60 0 0\n");
  RealWindow w(dir / "", "--seconds 120 --sensor-params " + params.string());
  INFO(w.log());
  w.click("Device");
  REQUIRE(w.waitForText("heading.badge", "heading: magnetometer", 15.0));
  CHECK(w.text("mag.trust") == "in use");
  REQUIRE(w.waitForText("heading.badge", "heading: gyro only", 10.0));
  const std::string reason = w.text("mag.trust");
  INFO("distrusted: " << reason << " / " << w.text("mag.line"));
  CHECK(reason != "in use");
  CHECK(w.text("mag.line").find("magnetometer: " + reason + " for ") != std::string::npos);
  CHECK(w.text("heading.badge").find("field last used") != std::string::npos);
  const auto shot = w.screenshot("badge-amber.png");
  const auto badge = w.item("heading badge");
  CHECK(badge[2] <= w.number("view.width") + 1.0);  // over the view, not the panels
  const Rgb amber = RealWindow::meanColour(shot, static_cast<int>(badge[0]), static_cast<int>(badge[1]),
                                           static_cast<int>(badge[2] - badge[0]), static_cast<int>(badge[3] - badge[1]));
  INFO("badge mean rgb " << amber.r << " " << amber.g << " " << amber.b);
  CHECK(amber.r > 0.6);
  CHECK(amber.g > 0.35);
  CHECK(amber.b < amber.g - 0.2);
  CHECK(w.number("mag.distrusted_samples") > 0.0);

  // After the disturbance (6 s, and the filter's settling), the field is used again.
  REQUIRE(w.waitForText("heading.badge", "heading: magnetometer", 15.0));
  CHECK(w.text("mag.trust") == "in use");
  const auto calm_shot = w.screenshot("badge-calm.png");
  const auto calm = w.item("heading badge");
  const Rgb grey = RealWindow::meanColour(calm_shot, static_cast<int>(calm[0]), static_cast<int>(calm[1]),
                                          static_cast<int>(calm[2] - calm[0]), static_cast<int>(calm[3] - calm[1]));
  INFO("calm badge mean rgb " << grey.r << " " << grey.g << " " << grey.b);
  CHECK(grey.r < 0.4);  // dark, not amber
  if (const char* keep = std::getenv("ARMTRACKER_WINDOW_SHOTS")) {
    std::filesystem::copy_file(shot, std::filesystem::path(keep) / "badge-amber.png",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(calm_shot, std::filesystem::path(keep) / "badge-calm.png",
                               std::filesystem::copy_options::overwrite_existing);
  }
  CHECK(w.close() == 0);
}

}  // namespace armtracker::test
