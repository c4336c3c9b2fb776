#include "real_window.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stb_image.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <thread>

namespace armtracker::test {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

bool have(const char* tool) { return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0; }

std::string readFile(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The process has exited (reaped here, its status kept); false while it runs.
bool exited(pid_t pid, std::optional<int>& status) {
  if (status) return true;
  int raw = 0;
  if (::waitpid(pid, &raw, WNOHANG) != pid) return false;
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return true;
}

void stop(pid_t pid) {
  if (pid <= 0) return;
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

}  // namespace

std::optional<std::string> missingWindowTools() {
  for (const char* tool : {"Xvfb", "xdotool", "import", "convert"}) {
    if (!have(tool)) {
      return std::string("needs ") + tool + " (apt-get install xvfb xdotool imagemagick)";
    }
  }
  return std::nullopt;
}

RealWindow::RealWindow(const fs::path& dir, const std::string& view_args, int width, int height)
    : dir_(dir), width_(width), height_(height) {
  // Xvfb picks a free display and writes its number to the pipe (-displayfd). Two servers
  // starting at once can pick the same number and one then exits: that one is started again.
  for (int attempt = 0; attempt < 5 && display_.empty(); ++attempt) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("real window: pipe failed");
    xvfb_ = ::fork();
    if (xvfb_ == 0) {
      ::close(fds[0]);
      ::dup2(fds[1], 3);
      const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
      ::execlp("Xvfb", "Xvfb", "-displayfd", "3", "-screen", "0", screen.c_str(), "-nolisten", "tcp", nullptr);
      ::_exit(127);
    }
    ::close(fds[1]);
    char number[16] = {};
    const ssize_t n = ::read(fds[0], number, sizeof number - 1);
    ::close(fds[0]);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    std::optional<int> xvfb_status;
    if (n <= 0 || exited(xvfb_, xvfb_status)) {
      stop(xvfb_);
      xvfb_ = -1;
      continue;
    }
    display_ = ":";  // appended: GCC 12's -Wrestrict misfires on ":" + std::string
    display_ += std::to_string(std::atoi(number));
  }
  if (display_.empty()) throw std::runtime_error("real window: Xvfb did not start (5 tries)");

  const fs::path log_file = dir_ / "view.log";
  const fs::path probe_file = dir_ / "probe.json";
  viewer_ = ::fork();
  if (viewer_ == 0) {
    ::setenv("DISPLAY", display_.c_str(), 1);
    ::setenv("ARMTRACKER_UI_PROBE", probe_file.c_str(), 1);
    const std::string command = std::string("exec ") + ARMTRACKER_EXE + " view --size " + std::to_string(width) + "x" +
                                std::to_string(height) + " " + view_args + " > '" + log_file.string() + "' 2>&1";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
    ::_exit(127);
  }
  if (!waitFor([](const nlohmann::json& p) { return p.value("frame", 0) >= 3; }, 60.0)) {
    const std::string printed = log();
    stop(viewer_);
    stop(xvfb_);
    viewer_ = xvfb_ = -1;
    throw std::runtime_error("real window: the viewer drew no frame within 60 s; it printed:\n" + printed);
  }
}

RealWindow::~RealWindow() {
  if (viewer_ > 0 && !exited(viewer_, exit_status_)) stop(viewer_);
  stop(xvfb_);
}

nlohmann::json RealWindow::probe() const {
  std::ifstream in(dir_ / "probe.json");
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

std::string RealWindow::text(const std::string& key) const {
  const nlohmann::json p = probe();
  if (!p.is_object() || !p.contains("texts") || !p["texts"].contains(key)) return "";
  const nlohmann::json& v = p["texts"][key];
  return v.is_string() ? v.get<std::string>() : v.dump();
}

double RealWindow::number(const std::string& key) const {
  const nlohmann::json p = probe();
  if (!p.is_object() || !p.contains("texts") || !p["texts"].contains(key) || !p["texts"][key].is_number()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return p["texts"][key].get<double>();
}

bool RealWindow::waitFor(const std::function<bool(const nlohmann::json&)>& done, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < end) {
    const nlohmann::json p = probe();
    if (p.is_object() && done(p)) return true;
    if (viewer_ > 0 && exited(viewer_, exit_status_)) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

bool RealWindow::waitForText(const std::string& key, const std::string& contains, double timeout_s) {
  return waitFor(
      [&](const nlohmann::json& p) {
        if (!p.contains("texts") || !p["texts"].contains(key)) return false;
        const nlohmann::json& v = p["texts"][key];
        return (v.is_string() ? v.get<std::string>() : v.dump()).find(contains) != std::string::npos;
      },
      timeout_s);
}

void RealWindow::waitFrames(int frames) {
  const int now = probe().value("frame", 0);
  waitFor([&](const nlohmann::json& p) { return p.value("frame", 0) >= now + frames; }, 20.0);
}

std::array<double, 4> RealWindow::item(const std::string& name) {
  std::array<double, 4> rect{};
  const bool found = waitFor(
      [&](const nlohmann::json& p) {
        if (!p.contains("items") || !p["items"].contains(name)) return false;
        for (int i = 0; i < 4; ++i) rect[static_cast<std::size_t>(i)] = p["items"][name][static_cast<std::size_t>(i)].get<double>();
        return true;
      },
      10.0);
  if (!found) throw std::runtime_error("real window: no widget '" + name + "' was drawn within 10 s; the probe: " + probe().dump());
  return rect;
}

void RealWindow::xdotool(const std::string& arguments) const {
  const std::string command = "DISPLAY=" + display_ + " xdotool " + arguments + " >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("real window: failed: xdotool " + arguments);
}

void RealWindow::movePointer(double x, double y) {
  const std::array<long, 2> to = {std::lround(x), std::lround(y)};
  // --sync waits for the pointer to move, which it never does when it is there already.
  if (pointer_ == to) return;
  xdotool("mousemove --sync " + std::to_string(to[0]) + " " + std::to_string(to[1]));
  pointer_ = to;
}

void RealWindow::moveTo(double x, double y) {
  movePointer(x, y);
  waitFrames(2);  // ImGui sees the pointer over the widget before the button goes down
}

void RealWindow::clickAt(double x, double y) {
  moveTo(x, y);
  xdotool("click 1");
  waitFrames(3);
}

std::array<double, 4> RealWindow::reveal(const std::string& name) {
  auto r = item(name);
  for (int step = 0; step < 60 && (r[1] < 0.0 || r[3] > height_); ++step) {
    movePointer(0.5 * (r[0] + r[2]), height_ / 2.0);
    xdotool(std::string("click ") + (r[3] > height_ ? "5" : "4"));  // wheel down / up
    waitFrames(2);
    r = item(name);
  }
  return r;
}

void RealWindow::click(const std::string& name) {
  const auto r = reveal(name);
  clickAt(0.5 * (r[0] + r[2]), 0.5 * (r[1] + r[3]));
}

void RealWindow::drag(double x0, double y0, double x1, double y1) {
  moveTo(x0, y0);
  xdotool("mousedown 1");
  waitFrames(2);
  for (int k = 1; k <= 4; ++k) {
    const double s = k / 4.0;
    movePointer(x0 + s * (x1 - x0), y0 + s * (y1 - y0));
    waitFrames(1);
  }
  waitFrames(2);
  xdotool("mouseup 1");
  waitFrames(3);
}

void RealWindow::key(const std::string& keys) {
  xdotool("key " + keys);
  waitFrames(3);
}

void RealWindow::type(const std::string& text) {
  xdotool("type --delay 30 '" + text + "'");
  waitFrames(3);
}

void RealWindow::typeInto(const std::string& name, const std::string& text) {
  click(name);
  key("ctrl+a");
  type(text);
  key("Return");
}

bool RealWindow::choose(const std::string& combo, const std::string& option) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (text(combo + ".value") == option) return true;
    click(combo);
    if (!waitFor([&](const nlohmann::json& p) { return p["items"].contains(combo + ": " + option); }, 5.0)) continue;
    click(combo + ": " + option);
    if (waitForText(combo + ".value", option, 3.0) && text(combo + ".value") == option) return true;
  }
  return false;
}

fs::path RealWindow::screenshot(const std::string& name) {
  waitFrames(2);
  const fs::path file = dir_ / name;
  const std::string command = "DISPLAY=" + display_ + " import -window root '" + file.string() + "' >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("real window: import failed for " + file.string());
  return file;
}

Rgb RealWindow::meanColour(const fs::path& png, int x, int y, int w, int h) {
  const std::string command = "convert '" + png.string() + "' -crop " + std::to_string(w) + "x" + std::to_string(h) + "+" +
                              std::to_string(x) + "+" + std::to_string(y) +
                              " +repage -resize 1x1! -format '%[fx:r] %[fx:g] %[fx:b]' info:";
  Rgb rgb{-1, -1, -1};
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return rgb;
  if (std::fscanf(pipe, "%lf %lf %lf", &rgb.r, &rgb.g, &rgb.b) != 3) rgb = {-1, -1, -1};
  ::pclose(pipe);
  return rgb;
}

int RealWindow::close() {
  if (!exited(viewer_, exit_status_)) {
    moveTo(20, 20);  // over the view, so the key goes to the viewer, not a text field
    xdotool("key Escape");
    const auto end = Clock::now() + std::chrono::seconds(15);
    while (!exited(viewer_, exit_status_) && Clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!exit_status_) {
      stop(viewer_);
      exit_status_ = -1;
    }
  }
  return *exit_status_;
}

std::string RealWindow::log() const { return readFile(dir_ / "view.log"); }

OrangeSplit orangeSplit(const fs::path& png, double view_width) {
  int width = 0, height = 0, channels = 0;
  unsigned char* data = stbi_load(png.c_str(), &width, &height, &channels, 3);
  if (!data) throw std::runtime_error("real window: cannot read " + png.string());
  const int x_end = std::min(width, static_cast<int>(view_width));
  const auto at = [&](int x, int y) { return data + (static_cast<std::size_t>(y) * width + x) * 3; };
  // Orange as tests/engine/test_screenshots.cpp tells it from skin, floor and background.
  const auto orange = [](const unsigned char* p) { return p[0] > 90 && p[0] - p[2] > 60 && p[0] >= p[1]; };
  const auto skin = [](const unsigned char* p) { return p[0] > 170 && p[2] > 150 && std::abs(p[0] - p[2]) < 40; };
  double skin_x = 0.0;
  long skin_n = 0;
  for (int y = 50; y < height - 50; ++y) {
    for (int x = 0; x < x_end; ++x) {
      if (skin(at(x, y))) skin_x += x, ++skin_n;
    }
  }
  OrangeSplit split;
  const double centre = skin_n > 0 ? skin_x / static_cast<double>(skin_n) : 0.5 * x_end;
  for (int y = 50; y < height - 50; ++y) {
    for (int x = 0; x < x_end; ++x) {
      if (orange(at(x, y))) (x < centre ? split.left : split.right)++;
    }
  }
  stbi_image_free(data);
  return split;
}

}  // namespace armtracker::test
