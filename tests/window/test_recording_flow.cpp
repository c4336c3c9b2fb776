// The Recording tab's recorder, driven in the real window: a path that cannot be opened is an
// error at once, in red; a good one is written where the panel says, and nothing else is.
#include <chrono>
#include <filesystem>
#include <thread>

#include "armtracker/io/arm_recording.hpp"
#include "window_test_support.hpp"

namespace armtracker::test {

TEST_CASE("window: Record to a folder that does not exist fails at once in red, Record then Stop writes the named file") {
  SKIP_WITHOUT_WINDOW_TOOLS();
  TempDir dir;
  RealWindow w(dir / "", "--seconds 180");
  INFO(w.log());
  w.click("Recording");
  CHECK(w.waitForText("tab", "Recording", 5.0));

  w.typeInto("recording file", "/no-such-folder/take.csv");
  w.click("Record");
  REQUIRE(w.waitForText("recording.error", "yes", 5.0));
  CHECK(w.text("recording.active") == "no");
  CHECK(w.text("recording.status").find("/no-such-folder/take.csv") != std::string::npos);
  const auto shot = w.screenshot("failed.png");
  const auto status = w.item("recording status");
  const Rgb red = RealWindow::meanColour(shot, static_cast<int>(status[0]), static_cast<int>(status[1]),
                                         static_cast<int>(status[2] - status[0]), static_cast<int>(status[3] - status[1]));
  INFO("status text mean rgb " << red.r << " " << red.g << " " << red.b);
  CHECK(red.r > red.g + 0.05);  // red text on the dark column

  const std::filesystem::path take = dir / "take.csv";
  w.typeInto("recording file", take.string());
  w.click("Record");
  REQUIRE(w.waitForText("recording.active", "yes", 5.0));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  w.click("Stop");
  REQUIRE(w.waitForText("recording.status", "wrote", 10.0));
  const std::string said = w.text("recording.status");
  INFO(said);
  CHECK(w.text("recording.error") == "no");
  CHECK(said.find(take.string()) != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(take.string() + ".csv"));
  REQUIRE(std::filesystem::exists(take));
  const ArmRecording recording = io::readArmRecording(take);
  // About 2 s at 100 Hz, and as many rows as the panel said.
  CHECK(recording.samples.size() > 150);
  CHECK(said.find("wrote " + std::to_string(recording.samples.size()) + " ") != std::string::npos);
  CHECK(w.close() == 0);
}

}  // namespace armtracker::test
