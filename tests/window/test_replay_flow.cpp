// The replay's seek slider, driven in the real window: a click or a drag seeks there, playing
// or paused, every time.
#include <chrono>
#include <cmath>
#include <thread>

#include "window_test_support.hpp"

namespace armtracker::test {

TEST_CASE("window: the replay's position slider seeks where it is clicked or dragged, playing and paused") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  const auto rec = dir / "rec.csv";
  REQUIRE(run("simulate --motion shoulder_abduction --seconds 40 --out " + rec.string()).status == 0);
  RealWindow w(dir / "", "--replay " + rec.string() + " --seconds 180");
  INFO(w.log());
  w.click("Recording");
  REQUIRE(w.waitFor([](const nlohmann::json& p) { return p["texts"].value("replay.position_s", 0.0) > 1.0; }, 10.0));
  const double duration_s = w.number("replay.duration_s");
  REQUIRE(duration_s == doctest::Approx(40.0).epsilon(0.02));
  const auto slider = w.item("position [s]");
  // ImGui maps the grab's travel, not the frame, to the range: within one grab (~2 s here).
  const double tolerance_s = 2.5;
  const auto positionNear = [&](double want_s) {
    return w.waitFor(
        [&](const nlohmann::json& p) { return std::abs(p["texts"].value("replay.position_s", -100.0) - want_s) < tolerance_s; },
        6.0);
  };

  const auto xAt = [&](double fraction) { return slider[0] + fraction * (slider[2] - slider[0]); };
  const double y = 0.5 * (slider[1] + slider[3]);

  // Playing: a click at 75 %, then a drag from 25 % to 50 %.
  w.clickAt(xAt(0.75), y);
  CHECK(positionNear(0.75 * duration_s));
  w.drag(xAt(0.25), y, xAt(0.5), y);
  CHECK(positionNear(0.5 * duration_s));

  // Paused: the position stays; two seeks in a row both land.
  w.click("Pause");
  REQUIRE(w.waitForText("replay.paused", "yes", 5.0));
  const double held = w.number("replay.position_s");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  CHECK(w.number("replay.position_s") == doctest::Approx(held).epsilon(0.005));
  w.clickAt(xAt(0.2), y);
  CHECK(positionNear(0.2 * duration_s));
  w.clickAt(xAt(0.6), y);
  CHECK(positionNear(0.6 * duration_s));
  CHECK(w.text("replay.paused") == "yes");
  CHECK(w.close() == 0);
}

}  // namespace armtracker::test
