// The Tuning tab in the real window: nothing cut off at the column's edge, a moved slider is
// applied by the tracker, auto-tune says what it fits (and runs on the live simulator), and the
// simulator's truth is plotted.
#include <cstdlib>
#include <filesystem>

#include "window_test_support.hpp"

namespace armtracker::test {

TEST_CASE("window: Tuning: widgets fit the column, a slider moved by the mouse is applied, auto-tune says what it fits, errors vs truth") {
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

  // Auto-tune runs on the simulator too: hovering says on what, without truth.
  CHECK(w.text("tuning.auto_tune") == "available");
  const auto button = w.reveal("Auto-tune");
  w.moveTo(0.5 * (button[0] + button[2]), 0.5 * (button[1] + button[3]));
  CHECK(w.waitForText("tooltip", "to the last 30 s by NIS consistency (no truth used)", 5.0));

  // The simulator knows the truth: the error plot shows it.
  w.reveal("plot");  // back up
  REQUIRE(w.choose("plot", "error vs truth"));
  CHECK(w.waitForText("tuning.plot", "error vs truth", 5.0));
  CHECK(w.waitForText("tuning.truth", "yes", 5.0));
  CHECK(w.close() == 0);
}


TEST_CASE("window: Tuning: auto-tune on the live simulator fits its last 30 s and reports by the sliders' labels, the meter coloured by direction") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  RealWindow w(dir / "", "--seconds 300");
  INFO(w.log());
  w.click("Tuning");
  REQUIRE(w.waitForText("tab", "Tuning", 5.0));
  // The meter: both sensors' window means, three significant digits, the words saying which way.
  REQUIRE(w.waitFor([](const nlohmann::json& p) { return p["texts"].value("tuning.meter.accel", "").find("accel: mean ") == 0; }, 10.0));
  CHECK(w.text("tuning.meter.mag").find(" (dof 1)") != std::string::npos);
  CHECK(w.text("tuning.auto_tune") == "available");
  // Until the window holds 13 s the button refuses, saying so; then it runs. A click that came
  // too early is repeated once the simulator has run long enough.
  const std::string done = "auto-tune on the last 30 s of the simulator: ";
  bool tuned = false;
  for (int attempt = 0; attempt < 3 && !tuned; ++attempt) {
    w.click("Auto-tune");
    REQUIRE(w.waitFor(
        [&](const nlohmann::json& p) {
          const std::string status = p["texts"].value("tuning.status", "");
          return status.find(done) == 0 || status.find("auto-tune needs 13 s of samples from the simulator") == 0;
        },
        60.0));
    tuned = w.text("tuning.status").find(done) == 0;
    // Refused: wait out the seconds it said (the simulator runs in real time), then try again.
    if (!tuned) w.waitFor([](const nlohmann::json&) { return false; }, 14.0);
  }
  const std::string status = w.text("tuning.status");
  INFO(status);
  REQUIRE(tuned);
  CHECK(status.find("accel direction noise [rad] ") != std::string::npos);
  CHECK(status.find("mag heading noise [rad] ") != std::string::npos);
  CHECK(status.find("gyro noise (process) [rad/sqrt(s)] ") != std::string::npos);
  CHECK(status.find("NIS over the last 10 s (as the meter): accel mean ") != std::string::npos);
  CHECK(status.find("truth") == std::string::npos);  // the live window carries no truth to report
  // Its result is submitted and applied like a slider's.
  CHECK(w.waitFor(
      [](const nlohmann::json& p) {
        return p["texts"].value("tuning.submitted_version", 0.0) >= 1.0 &&
               p["texts"].value("tuning.applied_version", -1.0) == p["texts"].value("tuning.submitted_version", -2.0);
      },
      5.0));

  // The meter's bar is drawn in its verdict's colour: green, red (NIS too large) or blue (too small).
  w.waitFrames(3);
  const std::string accel_text = w.text("tuning.meter.accel.text");
  const auto bar = w.reveal("meter: accel");  // scrolled back up from the button
  const std::filesystem::path shot = w.screenshot("tuning-meter.png");
  if (const char* keep = std::getenv("ARMTRACKER_WINDOW_SHOTS")) {  // kept for a person to look at
    std::filesystem::create_directories(keep);
    std::filesystem::copy_file(shot, std::filesystem::path(keep) / shot.filename(), std::filesystem::copy_options::overwrite_existing);
  }
  // The frame's tint, right of the fill unless the bar is full, and the fill itself at its left end.
  const Rgb left = RealWindow::meanColour(shot, static_cast<int>(bar[0]) + 2, static_cast<int>(bar[1]) + 3, 3,
                                          static_cast<int>(bar[3] - bar[1]) - 6);
  INFO(accel_text << " left r " << left.r << " g " << left.g << " b " << left.b);
  if (accel_text.find("NIS too large") == 0) {
    CHECK(left.r > left.g);
    CHECK(left.r > left.b);
  } else if (accel_text.find("NIS too small") == 0) {
    CHECK(left.b > left.r);
    CHECK(left.b > left.g);
  } else {
    CHECK(left.g > left.r);
    CHECK(left.g > left.b);
  }
  CHECK(w.close() == 0);
}

}  // namespace armtracker::test
