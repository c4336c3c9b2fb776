// `armtracker track --device` end to end against `armtracker virtual-device`: two real
// processes, a real pseudo-terminal between them.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/run_command.hpp"

namespace fs = std::filesystem;

namespace {

using Result = armtracker::test::CommandResult;

Result run(const std::string& arguments) {
  return armtracker::test::runCommand(std::string(ARMTRACKER_EXE) + " " + arguments);
}

std::size_t countLines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

}  // namespace

TEST_CASE("cli: track --device records live from virtual-device, with corruption and an unplug") {
  const fs::path dir = fs::temp_directory_path() / ("armtracker-cli-device-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path link = dir / "tty";
  // 12 s of motion at 4x real time (3 s of wall time), 1 % corruption, one unplug of 1 s of
  // motion at 5 s; the tracker starts reading before the first frame and listens for 6 s, so a
  // device that is slow to start on a loaded machine still streams all of it.
  const std::string device_command = std::string(ARMTRACKER_EXE) + " virtual-device --motion elbow_flexion_extension" +
                                     " --seconds 12 --pace 4 --corrupt 0.01 --unplug-every 5 --unplug-for 1 --link " +
                                     link.string() + " > " + (dir / "vd.log").string() + " 2>&1 &";
  REQUIRE(std::system(("sleep 0.3 && " + device_command).c_str()) == 0);
  const Result track = run("track --device " + link.string() + " --seconds 6 --out " + (dir / "arm.csv").string());
  INFO(track.output);
  CHECK(track.status == 0);
  CHECK(track.output.find("reconnects 1") != std::string::npos);
  CHECK(track.output.find("CRC failures 0,") == std::string::npos);
  // 12 s at 100 Hz, minus the 2 s T-pose window, the unplugged second and ~29 % corrupted
  // frames: well over 400 rows.
  CHECK(countLines(dir / "arm.csv") > 400);
  std::ifstream csv(dir / "arm.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header == "t,q_w,q_x,q_y,q_z,elbow_deg,elbow_x,elbow_y,elbow_z,wrist_x,wrist_y,wrist_z");
  fs::remove_all(dir);
}

TEST_CASE("cli: track --device with a path that does not exist names it, --seconds needs --device") {
  const Result missing = run("track --device /nonexistent/ttyACM7 --seconds 0.3 --out /tmp/never.csv");
  CHECK(missing.status == 1);
  CHECK(missing.output.find("/nonexistent/ttyACM7: open failed: No such file or directory") != std::string::npos);
  const Result stray = run("track --in x.csv --seconds 3 --out y.csv");
  CHECK(stray.status == 2);
  CHECK(stray.output.find("--seconds goes with --device") != std::string::npos);
  const Result bad = run("virtual-device --corrupt 2");
  CHECK(bad.status == 2);
  CHECK(bad.output.find("byte_corruption_rate") != std::string::npos);
}

TEST_CASE("cli: track --device --protocol um7 sets up virtual-device's UM7 (per-sensor raw batches at start) and tracks it") {
  const fs::path dir = fs::temp_directory_path() / ("armtracker-cli-um7-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path link = dir / "tty";
  // 12 s of motion at 4x real time; the UM7 starts in per-sensor raw batches at 50 Hz, the
  // tracker asks for all raw at 100 Hz and 230400 baud.
  const std::string device_command = std::string(ARMTRACKER_EXE) +
                                     " virtual-device --protocol um7 --um7-broadcast raw --um7-rate 50 --motion elbow_flexion_extension" +
                                     " --seconds 12 --pace 4 --link " + link.string() + " > " + (dir / "vd.log").string() + " 2>&1 &";
  REQUIRE(std::system(("sleep 0.3 && " + device_command).c_str()) == 0);
  const Result track = run("track --device " + link.string() + " --protocol um7 --um7-baud 230400 --seconds 5 --out " +
                           (dir / "arm.csv").string());
  INFO(track.output);
  CHECK(track.status == 0);
  CHECK(track.output.find("UM7 configured: firmware U71C, all-raw at 100 Hz, health 1 Hz, 230400 baud") != std::string::npos);
  CHECK(track.output.find("; health ok; 0 torn readings, 0 incomplete samples, 0 without magnetometer") != std::string::npos);
  CHECK(countLines(dir / "arm.csv") > 500);  // ~12 s at 100 Hz less the T-pose window and the start
  std::ifstream log(dir / "vd.log");
  const std::string vd((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  CHECK(vd.find("a UM7 (firmware U71C) at 115200 baud, broadcasting raw at 50 Hz") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("cli: a UM7 switched to a baud too low for its rates reports COMM_OVERFLOW in the log as it happens") {
  const fs::path dir = fs::temp_directory_path() / ("armtracker-cli-um7-slow-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path link = dir / "tty";
  const std::string device_command = std::string(ARMTRACKER_EXE) + " virtual-device --protocol um7 --seconds 8 --link " +
                                     link.string() + " > " + (dir / "vd.log").string() + " 2>&1 &";
  REQUIRE(std::system(("sleep 0.3 && " + device_command).c_str()) == 0);
  // All raw at 100 Hz is 5.1 kB/s; 9600 baud carries 960 B/s.
  const Result track =
      run("track --device " + link.string() + " --protocol um7 --um7-baud 9600 --seconds 5 --out " + (dir / "arm.csv").string());
  INFO(track.output);
  CHECK(track.output.find("UM7 configured: firmware U71C, all-raw at 100 Hz, health 1 Hz, 9600 baud") != std::string::npos);
  CHECK(track.output.find("UM7 health: comm overflow") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("cli: the UM7 options are checked and go with --protocol um7") {
  const Result bad_form = run("track --device /dev/null --protocol um7 --um7-broadcast euler --out /tmp/never.csv");
  CHECK(bad_form.status == 2);
  CHECK(bad_form.output.find("--um7-broadcast: 'euler', expected all-raw, raw, processed or all-processed (or keep)") !=
        std::string::npos);
  const Result bad_baud = run("track --device /dev/null --protocol um7 --um7-baud 14400 --out /tmp/never.csv");
  CHECK(bad_baud.status == 2);
  CHECK(bad_baud.output.find("--um7-baud: 14400, expected 9600 19200") != std::string::npos);
  const Result no_um7 = run("track --device /dev/null --um7-rate 50 --out /tmp/never.csv");
  CHECK(no_um7.status == 2);
  CHECK(no_um7.output.find("--um7-broadcast, --um7-rate and --um7-baud go with --protocol um7") != std::string::npos);
  const Result keep = run("virtual-device --protocol um7 --um7-broadcast keep");
  CHECK(keep.status == 2);
  CHECK(keep.output.find("expected all-raw, raw, processed or all-processed") != std::string::npos);
  const Result view = run("view --headless --um7-rate 20");
  CHECK(view.status == 2);
  CHECK(view.output.find("--protocol and the --um7-* options go with --device PATH") != std::string::npos);
}
