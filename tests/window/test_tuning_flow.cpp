// The Tuning tab in the real window: nothing cut off at the column's edge, a moved slider is
// applied by the tracker, a greyed auto-tune says why, and the simulator's truth is plotted.
#include "window_test_support.hpp"

namespace armtracker::test {

TEST_CASE("window: Tuning: widgets fit the column, a slider moved by the mouse is applied, greyed auto-tune says why, errors vs truth") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  RealWindow w(dir / "", "--seconds 180");
  INFO(w.log());
  w.click("Tuning");
  REQUIRE(w.waitForText("tab", "Tuning", 5.0));
  w.waitFrames(3);
  const nlohmann::json probe = w.probe();
  const double left = w.number("panel.x"), right = left + w.number("panel.width");
  for (const auto& [name, rect] : probe["items"].items()) {
    if (rect[2].get<double>() <= left) continue;  // over the view (the banner), not in the column
    CAPTURE(name);
    CHECK(rect[0].get<double>() >= left - 0.5);
    CHECK(rect[2].get<double>() <= right + 0.5);
  }

  // A click on the first knob's slider moves it: a new config, which the worker applies.
  const std::string knob = "gyro noise (process) [rad/sqrt(s)]";
  const double submitted = w.number("tuning.submitted_version");
  const auto slider = w.item(knob);
  w.clickAt(slider[0] + 0.3 * (slider[2] - slider[0]), 0.5 * (slider[1] + slider[3]));
  CHECK(w.waitFor([&](const nlohmann::json& p) { return p["texts"].value("tuning.submitted_version", 0.0) > submitted; }, 5.0));
  CHECK(w.waitFor(
      [](const nlohmann::json& p) {
        return p["texts"].value("tuning.applied_version", -1.0) == p["texts"].value("tuning.submitted_version", -2.0);
      },
      5.0));

  // Auto-tune needs a replayed recording: greyed on the simulator, and hovering says why.
  CHECK(w.text("tuning.auto_tune") == "unavailable");
  const auto button = w.reveal("Auto-tune on the recording");
  w.moveTo(0.5 * (button[0] + button[2]), 0.5 * (button[1] + button[3]));
  CHECK(w.waitForText("tooltip", "replayed recording", 5.0));

  // The simulator knows the truth: the error plot shows it.
  w.reveal("plot");  // back up
  REQUIRE(w.choose("plot", "error vs truth"));
  CHECK(w.waitForText("tuning.plot", "error vs truth", 5.0));
  CHECK(w.waitForText("tuning.truth", "yes", 5.0));
  CHECK(w.close() == 0);
}

}  // namespace armtracker::test
