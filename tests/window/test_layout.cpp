// The window's layout: the panels docked beside the 3-D view, resizable, with text that scales.
#include <cmath>

#include "window_test_support.hpp"

namespace armtracker::test {

TEST_CASE("window: the panels dock beside the view, dragging their edge resizes both, A+, Ctrl+minus scale the text, P hides them") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  RealWindow w(dir / "", "--seconds 180");
  INFO(w.log());
  // Docked: the column is 460 px at 1600 x 900, and the view ends where it starts.
  CHECK(w.number("panel.x") == doctest::Approx(1140.0));
  CHECK(w.number("view.width") == doctest::Approx(1140.0));
  const auto docked = w.screenshot("docked.png");
  // The column below its widgets is the panels' opaque background; the view beside it is the
  // lit floor (nothing of the scene shows through the column).
  const Rgb column = RealWindow::meanColour(docked, 1200, 650, 350, 150);
  const Rgb floor = RealWindow::meanColour(docked, 900, 650, 200, 150);
  INFO("column " << column.r << ", floor " << floor.r);
  CHECK(column.r < 0.09);
  CHECK(floor.r > column.r + 0.1);

  // A person drags the column's left edge from x = 1141 to x = 900.
  w.drag(1141, 600, 900, 600);
  CHECK(w.number("panel.x") == doctest::Approx(900.0).epsilon(0.01));
  CHECK(w.number("view.width") == doctest::Approx(w.number("panel.x")));
  const auto wider = w.screenshot("wider.png");
  const Rgb taken = RealWindow::meanColour(wider, 950, 650, 150, 150);  // was floor, now the column
  INFO("after the drag " << taken.r);
  CHECK(taken.r < 0.09);

  // Text size: the A+ tab, then Ctrl+minus back, then Ctrl+plus twice; the tabs grow with it.
  const auto tab_before = w.item("Calibration");
  w.click("A+");
  CHECK(w.waitForText("text.scale", "1.125", 5.0));
  w.moveTo(400, 400);
  w.key("ctrl+minus");
  CHECK(w.waitForText("text.scale", "1", 5.0));
  CHECK(w.number("text.scale") == doctest::Approx(1.0));
  w.key("ctrl+plus ctrl+plus");
  CHECK(w.waitFor([](const nlohmann::json& p) { return p["texts"].value("text.scale", 0.0) == 1.25; }, 5.0));
  w.waitFrames(3);
  const auto tab_after = w.item("Calibration");
  const double height_before = tab_before[3] - tab_before[1], height_after = tab_after[3] - tab_after[1];
  INFO("tab height " << height_before << " -> " << height_after);
  CHECK(height_after == doctest::Approx(1.25 * height_before).epsilon(0.15));

  // P hides the panels: the view takes the whole width.
  w.key("p");
  CHECK(w.waitFor([](const nlohmann::json& p) { return p["texts"].value("view.width", 0.0) == 1600.0; }, 5.0));
  CHECK_FALSE(w.probe()["items"].contains("Calibration"));
  const auto hidden = w.screenshot("hidden.png");
  CHECK(RealWindow::meanColour(hidden, 1200, 650, 350, 150).r > 0.12);  // the floor, where the column was
  CHECK(w.close() == 0);
}

}  // namespace armtracker::test
