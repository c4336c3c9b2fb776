// The calibration wizard in the real window, on the built-in simulator (whose person follows
// the instructions): every step clicked through to "complete", then the left arm's profile put
// into use moves the highlight to the figure's left arm.
#include "window_test_support.hpp"

namespace armtracker::test {
namespace {

// Presses Begin (or `button`) once the simulated person holds the step's pose, as a person
// waits to be ready, and waits until the step passed.
void captureStep(RealWindow& w, const std::string& step, const std::string& button = "Begin") {
  CAPTURE(step);
  REQUIRE(w.waitForText("wizard.step", step, 5.0));
  if (step != "Magnetometer") REQUIRE(w.waitForText("person", "holding", 20.0));
  w.click(button);
}

}  // namespace

TEST_CASE("window: the wizard clicked through on the simulator ends complete, the left arm's profile moves the highlight") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  RealWindow w(dir / "", "--seconds 400");
  INFO(w.log());
  INFO("the wizard says: " << w.text("wizard.message") << " (" << w.text("wizard.phase") << "); the person: " << w.text("person"));
  REQUIRE(w.waitForText("tab", "Calibration", 5.0));
  w.moveTo(300, 300);
  w.key("t");  // no trails: their colours would count as the arm's orange
  const OrangeSplit before = orangeSplit(w.screenshot("right.png"), w.number("view.width"));

  w.click("left arm");
  REQUIRE(w.waitForText("wizard.outcome.Arm", "ok", 5.0));
  w.click("Next >");
  w.click("Use measured");
  REQUIRE(w.waitForText("wizard.outcome.Segment lengths", "ok", 5.0));
  w.click("Next >");

  captureStep(w, "Elbow potentiometer");
  REQUIRE(w.waitFor([](const nlohmann::json& p) { return p["items"].contains("Begin (flexed)"); }, 20.0));
  captureStep(w, "Elbow potentiometer", "Begin (flexed)");
  REQUIRE(w.waitForText("wizard.outcome.Elbow potentiometer", "ok", 20.0));
  w.click("Next >");
  captureStep(w, "Gyro bias");
  REQUIRE(w.waitForText("wizard.outcome.Gyro bias", "ok", 20.0));
  w.click("Next >");
  captureStep(w, "Magnetometer");
  REQUIRE(w.waitForText("wizard.outcome.Magnetometer", "ok", 70.0));
  w.click("Next >");
  captureStep(w, "T-pose");
  REQUIRE(w.waitForText("wizard.outcome.T-pose", "ok", 20.0));
  w.click("Next >");

  REQUIRE(w.waitForText("wizard.step", "Done", 5.0));
  CHECK(w.text("wizard.complete") == "yes");
  CHECK(w.text("wizard.message").find("complete") != std::string::npos);
  w.click("Use this profile now");
  CHECK(w.waitForText("calibration.status", "left", 10.0));
  // The figure now poses the left arm: the orange is on the other side of the figure.
  REQUIRE(w.waitForText("status", "tracking", 20.0));
  const OrangeSplit after = orangeSplit(w.screenshot("left.png"), w.number("view.width"));
  INFO("orange pixels left/right of the figure's centre: before " << before.left << "/" << before.right << ", after "
                                                                   << after.left << "/" << after.right);
  CHECK(before.left + before.right > 200);
  CHECK(after.left + after.right > 200);
  CHECK((before.left > before.right) != (after.left > after.right));
  CHECK(w.close() == 0);
}

}  // namespace armtracker::test
