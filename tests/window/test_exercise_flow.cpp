// The Exercise tab and the patient's view, driven in the real window: the therapist opens the
// tab, chooses reach at level 1 and a short session, starts it; the panels give way to the
// patient's view (the instruction in large text, the score out of its maximum, countdowns that
// count down); P brings the panels back for Stop, and the complete screen gives the summary
// and the folder the report files were written to.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "window_test_support.hpp"

namespace armtracker::test {
namespace {

// ARMTRACKER_WINDOW_SHOTS=DIR keeps the screenshots (the test's folder is removed at its end).
void keep(const std::filesystem::path& shot) {
  if (const char* dir = std::getenv("ARMTRACKER_WINDOW_SHOTS")) {
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(shot, std::filesystem::path(dir) / shot.filename(), std::filesystem::copy_options::overwrite_existing);
  }
}

}  // namespace

TEST_CASE("window: the Exercise tab starts reach level 1, the patient view counts down over the view, Stop writes the report") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  const std::filesystem::path db = dir / "history.sqlite";  // never the user's own history
  RealWindow w(dir / "", "--seconds 240 --db " + db.string());
  INFO(w.log());
  w.click("Exercise");
  REQUIRE(w.waitForText("tab", "Exercise", 5.0));
  CHECK(w.text("exercise.phase") == "idle");
  CHECK(w.text("exercise.shown") == "no");

  REQUIRE(w.choose("exercise", "reach"));
  REQUIRE(w.choose("level", "1"));
  w.typeInto("duration [s]", "40");
  w.typeInto("patient id", "p-017");
  CHECK(w.waitForText("exercise.history", "no sessions yet", 5.0));
  const std::filesystem::path reports = dir / "reports";
  w.typeInto("report folder", reports.string());
  w.click("Start exercise");
  REQUIRE(w.waitForText("exercise.shown", "yes", 10.0));

  // The panels are hidden: the patient's view has the whole window.
  CHECK(w.waitFor([](const nlohmann::json& p) { return p["texts"].value("view.width", 0.0) == 1600.0; }, 5.0));
  CHECK_FALSE(w.probe()["items"].contains("Stop exercise"));
  REQUIRE(w.waitForText("exercise.instruction", "Reach the green target", 20.0));  // after the T-pose
  CHECK(w.text("exercise.score") == "0 / 800");  // 8 targets of 100, none touched yet
  CHECK(w.number("exercise.instruction_px") >= 40.0);
  // Its window fits its text a frame or two after it appears (ImGui's auto-resize).
  CHECK(w.waitFor(
      [](const nlohmann::json& p) {
        const auto& r = p["items"].value("patient instruction", nlohmann::json::array());
        return r.size() == 4 && r[3].get<double>() - r[1].get<double>() >= 56.0;
      },
      5.0));
  const auto instruction = w.item("patient instruction");
  INFO("instruction " << instruction[0] << " " << instruction[1] << " " << instruction[2] << " " << instruction[3]);
  CHECK(instruction[3] - instruction[1] >= 56.0);  // 56 px text in its box, legible from 3 m
  CHECK(instruction[0] >= 0.0);
  CHECK(instruction[2] <= 1600.0);
  const auto shot = w.screenshot("patient-view.png");
  keep(shot);
  // White text on the dark box where the instruction is drawn.
  const Rgb box = RealWindow::meanColour(shot, static_cast<int>(instruction[0]), static_cast<int>(instruction[1]),
                                         static_cast<int>(instruction[2] - instruction[0]),
                                         static_cast<int>(instruction[3] - instruction[1]));
  INFO("instruction box mean rgb " << box.r << " " << box.g << " " << box.b);
  CHECK(box.r > 0.08);
  CHECK(box.r < 0.6);

  // Both countdowns count down.
  const double session_before = w.number("exercise.time_left_s"), target_before = w.number("exercise.target_left_s");
  INFO("time left " << session_before << " s, this target " << target_before << " s");
  CHECK(session_before <= 40.0);
  CHECK(session_before > 20.0);
  CHECK(std::isfinite(target_before));
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  const double session_after = w.number("exercise.time_left_s");
  CHECK(session_after < session_before - 1.5);
  CHECK(w.text("exercise.time_left").find(':') != std::string::npos);

  // P brings the panels back beside the view; Stop ends the session.
  w.key("p");
  CHECK(w.waitFor([](const nlohmann::json& p) { return p["texts"].value("view.width", 1600.0) < 1600.0; }, 5.0));
  CHECK(w.text("exercise.shown") == "yes");  // the patient's view stays, over the narrower view
  keep(w.screenshot("patient-view-panels.png"));
  w.click("Stop exercise");
  REQUIRE(w.waitForText("exercise.complete", "yes", 10.0));
  CHECK(w.text("exercise.phase") == "complete");
  CHECK(w.text("exercise.error") == "no");
  const std::string summary = w.text("exercise.summary");
  INFO(summary);
  CHECK(summary.find("Score 0 / 800") != std::string::npos);
  CHECK(summary.find("Targets reached: 0 of 8") != std::string::npos);
  const std::string report = w.text("exercise.report");
  INFO(report);
  REQUIRE(report.rfind("Report saved in " + reports.string() + "/p-017-reach-", 0) == 0);
  const std::filesystem::path folder = report.substr(std::string("Report saved in ").size());
  for (const char* name : {"report.html", "report.pdf", "summary.json", "samples.csv", "plot.png"}) {
    INFO(name);
    CHECK(std::filesystem::exists(folder / name));
  }
  // The session went into p-017's history, which the tab now lists.
  CHECK(w.text("exercise.status").find("recorded in p-017's history") != std::string::npos);
  CHECK(std::filesystem::exists(db));
  CHECK(w.waitForText("exercise.history", "reach", 5.0));
  CHECK(w.text("exercise.history").find("no sessions yet") == std::string::npos);
  const auto card = w.item("patient complete");
  CHECK(card[2] <= w.number("view.width") + 1.0);  // over the view, never the panels
  keep(w.screenshot("complete.png"));
  CHECK(w.close() == 0);
}

}  // namespace armtracker::test
