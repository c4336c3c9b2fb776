// The engine's commands end to end: screenshot and view (headless EGL, and a real window
// under Xvfb), their files and their errors. The panels' flows in the real window are in
// tests/window.
#include <doctest/doctest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include "cli_support.hpp"
#include "stream/udp_test_support.hpp"
#include "support/osc_reader.hpp"

using armtracker::test::run;
using armtracker::test::TempDir;
namespace fs = std::filesystem;

namespace {

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian); {0, 0} if not a PNG.
std::pair<std::uint32_t, std::uint32_t> pngSize(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char b[24] = {};
  in.read(reinterpret_cast<char*>(b), 24);
  if (!in || b[0] != 0x89 || b[1] != 'P' || b[2] != 'N' || b[3] != 'G') return {0, 0};
  auto be32 = [&](int i) { return (std::uint32_t(b[i]) << 24) | (std::uint32_t(b[i + 1]) << 16) | (std::uint32_t(b[i + 2]) << 8) | b[i + 3]; };
  return {be32(16), be32(20)};
}

bool haveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("screenshot writes a PNG of the requested size for a pose and for a recording at T") {
  TempDir dir;
  const auto shot = dir / "pose.png";
  const auto r = run("screenshot --out " + shot.string() + " --quat 0.9239,0,0,0.3827 --elbow 45 --size 400x300");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("screenshot 400x300") != std::string::npos);
  CHECK(pngSize(shot) == std::make_pair(400u, 300u));

  const auto rec = dir / "rec.csv";
  REQUIRE(run("simulate --motion elbow_flexion_extension --seconds 6 --out " + rec.string()).status == 0);
  const auto at = dir / "at.png";
  const auto r2 = run("screenshot --out " + at.string() + " --replay " + rec.string() + " --at 5 --size 320x180");
  INFO(r2.output);
  CHECK(r2.status == 0);
  CHECK(pngSize(at) == std::make_pair(320u, 180u));
}

TEST_CASE("screenshot rejects bad input with a message and exit status 2") {
  TempDir dir;
  const auto out = (dir / "x.png").string();
  auto r = run("screenshot --out " + out + " --quat 0,0,0,0 --elbow 10");
  CHECK(r.status == 2);
  CHECK(r.output.find("--quat: '0,0,0,0' is not a rotation") != std::string::npos);
  r = run("screenshot --out " + out + " --quat 1,0,0 --elbow 10");
  CHECK(r.status == 2);
  CHECK(r.output.find("expected w,x,y,z") != std::string::npos);
  r = run("screenshot --out " + out);
  CHECK(r.status == 2);
  CHECK(r.output.find("give either --quat") != std::string::npos);
  const auto bad = dir.write("broken.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{\"mesh\": 7}]}");
  r = run("screenshot --out " + out + " --quat 1,0,0,0 --elbow 0 --model " + bad.string());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("broken.gltf") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
  r = run("screenshot --out " + out + " --quat 1,0,0,0 --elbow 0 --size 10x10");
  CHECK(r.status == 2);
  CHECK(r.output.find("--size") != std::string::npos);
}

TEST_CASE("view without a display renders the simulator headless and writes a contact sheet") {
  TempDir dir;
  const auto sheet = dir / "sheet.png";
  const auto r = run("view --headless --seconds 3 --frames 2 --size 160x90 --out " + sheet.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("2 frames -> " + sheet.string()) != std::string::npos);
  // Two 160x90 frames side by side with 4-pixel gutters.
  CHECK(pngSize(sheet) == std::make_pair(2u * 160u + 3u * 4u, 90u + 2u * 4u));
  CHECK(r.output.find("pipeline: simulator") != std::string::npos);
}

TEST_CASE("view opens a real window under Xvfb and tracks the simulator in it") {
  if (!haveXvfb()) {
    MESSAGE("skipped: xvfb-run is not installed (apt-get install xvfb xauth)");
    return;
  }
  const std::string command = std::string("xvfb-run -a -s '-screen 0 1280x720x24' ") + ARMTRACKER_EXE +
                              " view --seconds 3 --size 640x360 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  INFO(output);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(output.find("viewer: drag to orbit") != std::string::npos);  // the window path, not headless
  CHECK(output.find("no display") == std::string::npos);
  const auto at = output.find("viewer: ");
  CHECK(at != std::string::npos);
  CHECK(output.find(" frames, ") != std::string::npos);
  CHECK(output.find("pipeline: simulator") != std::string::npos);
}

TEST_CASE("view --record to a file that cannot be made stops at start, exit 2, naming it") {
  TempDir dir;
  const auto rec = dir / "no-such-dir" / "live.csv";
  const auto r = run("view --headless --seconds 4 --frames 1 --size 320x180 --no-panels --out " + (dir / "s.png").string() +
                     " --record " + rec.string());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("--record: cannot open for writing '" + rec.string() + "': No such file or directory") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "s.png"));  // it stopped before the run
}

TEST_CASE("view records the live stream, streams it and scores an exercise while it draws") {
  TempDir dir;
  const auto rec = dir / "live.csv";
  const auto report = dir / "report";
  const auto r = run("view --headless --seconds 4 --frames 1 --size 320x180 --no-panels --out " + (dir / "s.png").string() +
                     " --motion shoulder_flexion --record " + rec.string() + " --udp 127.0.0.1:39599 --exercise rom --report " +
                     report.string() + " --patient P-3");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find(" rows to " + rec.string()) != std::string::npos);  // "wrote N rows to FILE"
  CHECK(r.output.find("streamed ") != std::string::npos);
  CHECK(std::filesystem::exists(report / "summary.json"));
  CHECK(std::filesystem::exists(report / "plot.png"));
  CHECK(std::filesystem::exists(report / "report.pdf"));
  std::ifstream html_in(report / "report.html");
  const std::string html((std::istreambuf_iterator<char>(html_in)), std::istreambuf_iterator<char>());
  CHECK(html.find("ID P-3") != std::string::npos);
  CHECK(html.find("live session") != std::string::npos);
  // The live recording is a recording: track reads it back.
  const auto back = run("track --in " + rec.string() + " --out " + (dir / "arm.csv").string());
  INFO(back.output);
  CHECK(back.status == 0);
  CHECK(back.output.find("samples tracked") != std::string::npos);
}

TEST_CASE("view rejects exercise options without --exercise, and a bad stream destination") {
  auto r = run("view --headless --seconds 1 --level 2");
  CHECK(r.status == 2);
  CHECK(r.output.find("go with --exercise NAME") != std::string::npos);
  r = run("view --headless --seconds 1 --patient P-3");
  CHECK(r.status == 2);
  CHECK(r.output.find("--patient and --patient-name go with --exercise NAME") != std::string::npos);
  r = run("view --headless --seconds 1 --udp 127.0.0.1:notaport");
  CHECK(r.status == 2);
  CHECK(r.output.find("notaport") != std::string::npos);
}

TEST_CASE("view --device draws a virtual tracker's stream: the serial path, not the simulator") {
  TempDir dir;
  const auto link = dir / "tty";
  const std::string device = std::string(ARMTRACKER_EXE) + " virtual-device --motion reach_up --seconds 8 --pace 2 --link " +
                             link.string() + " > " + (dir / "vd.log").string() + " 2>&1 &";
  REQUIRE(std::system(device.c_str()) == 0);
  for (int i = 0; i < 100 && !std::filesystem::exists(link); ++i) usleep(20000);  // the pty appears
  const auto r = run("view --headless --no-panels --seconds 3 --frames 1 --size 160x90 --device " + link.string() +
                     " --out " + (dir / "s.png").string());
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("pipeline: device " + link.string()) != std::string::npos);
  CHECK(r.output.find("link: 0 frames ok") == std::string::npos);
}

TEST_CASE("view rejects a bad --vmc-mode or --vmc-rate, naming the option, the value and what was expected") {
  auto r = run("view --headless --seconds 1 --vmc 127.0.0.1:39598 --vmc-mode normalized");
  CHECK(r.status == 2);
  CHECK(r.output.find("--vmc-mode: 'normalized', expected non-normalised") != std::string::npos);
  r = run("view --headless --seconds 1 --vmc 127.0.0.1:39598 --vmc-rate 0");
  CHECK(r.status == 2);
  CHECK(r.output.find("--vmc-rate: '0' Hz, expected more than 0 and at most 1000 bundles per second") != std::string::npos);
  r = run("view --headless --seconds 1 --vmc 127.0.0.1:39598 --vmc-rate fast");
  CHECK(r.status == 2);
  CHECK(r.output.find("--vmc-rate: 'fast' is not a number") != std::string::npos);
  r = run("view --headless --seconds 1 --vmc-mode normalised");
  CHECK(r.status == 2);
  CHECK(r.output.find("--vmc-mode and --vmc-rate go with --vmc HOST:PORT") != std::string::npos);
  r = run("view --help");
  CHECK(r.status == 0);
  CHECK(r.output.find("--vmc-mode non-normalised|normalised") != std::string::npos);
}

TEST_CASE("view --vmc sends the drawn model's bones at --vmc-rate, with the tracking state in /VMC/Ext/OK") {
  armtracker::test::LoopbackReceiver receiver;
  std::vector<std::vector<std::uint8_t>> bundles;
  std::atomic<bool> done{false};
  std::thread listen([&] {
    while (!done.load()) {
      auto bundle = receiver.receive(50);
      if (!bundle.empty()) bundles.push_back(std::move(bundle));
    }
  });
  TempDir dir;
  // 4 s: the simulator's T-pose window (2 s) and then tracking.
  const auto r = run("view --headless --no-panels --seconds 4 --frames 1 --size 160x90 --no-udp --out " + (dir / "s.png").string() +
                     " --vmc 127.0.0.1:" + std::to_string(receiver.port()) + " --vmc-mode normalised --vmc-rate 30");
  done.store(true);
  listen.join();
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("normalised bones of human.glb, at most 30 Hz") != std::string::npos);
  REQUIRE(bundles.size() > 30);
  int calibrating = 0, tracking = 0;
  for (const auto& bundle : bundles) {
    const auto messages = armtracker::test::readOscBundle(bundle);
    REQUIRE(messages.size() == 7);
    REQUIRE(messages[0].types == "iiii");
    if (messages[0].i(1) == 2 && messages[0].i(3) == 0) ++calibrating;
    if (messages[0].i(1) == 3 && messages[0].i(3) == 1) ++tracking;
    // human.glb's rightShoulder node translation (-0.035, 0.0875, 0), X negated: the drawn
    // model's clavicle, not the BVH skeleton's.
    CHECK(messages[3].s(0) == "RightShoulder");
    CHECK(messages[3].f(1) == doctest::Approx(0.035).epsilon(1e-5));
    CHECK(messages[3].f(2) == doctest::Approx(0.0875).epsilon(1e-5));
  }
  CHECK(calibrating > 0);
  CHECK(tracking > 0);
  CHECK(calibrating + tracking == static_cast<int>(bundles.size()));
  // 30 Hz on the sender's clock: T of the last bundle against the count.
  const float last_t_s = armtracker::test::readOscBundle(bundles.back())[1].f(0);
  CHECK(static_cast<double>(bundles.size() - 1) == doctest::Approx(30.0 * last_t_s).epsilon(0.05));
}
