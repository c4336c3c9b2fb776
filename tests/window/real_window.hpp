#pragma once
// The viewer in a real window, driven as a person drives it: an X server of its own (Xvfb),
// `armtracker view ARGS` in it with the window's test probe on (ARMTRACKER_UI_PROBE, see
// engine/ui/include/armtracker/ui/ui_probe.hpp), real pointer and key events through xdotool,
// and the screen through ImageMagick's `import`. Widgets are found by their visible labels in
// the probe, so a test clicks "Record" where the window drew it, at any layout or text size.
#include <sys/types.h>

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace armtracker::test {

// Why these tests cannot run here (a tool is missing), or nullopt.
std::optional<std::string> missingWindowTools();

struct Rgb {
  double r = 0, g = 0, b = 0;  // [0, 1]
};

// The tracked arm's orange pixels in a screenshot's view ([0, view_width) without its top and
// bottom 50 px, where the banner and status bar go), either side of the figure's centre line
// (the mean x of its light, near-grey skin pixels).
struct OrangeSplit {
  int left = 0, right = 0;
};
OrangeSplit orangeSplit(const std::filesystem::path& png, double view_width);

class RealWindow {
 public:
  // Starts Xvfb (width × height) and the viewer (`view --size WxH ARGS`), and waits for the
  // window's first probed frame; throws std::runtime_error with the viewer's log otherwise.
  RealWindow(const std::filesystem::path& dir, const std::string& view_args, int width = 1600, int height = 900);
  ~RealWindow();
  RealWindow(const RealWindow&) = delete;
  RealWindow& operator=(const RealWindow&) = delete;

  // The newest frame's probe: {"frame": N, "items": {...}, "texts": {...}}.
  nlohmann::json probe() const;
  std::string text(const std::string& key) const;   // "" if absent
  double number(const std::string& key) const;      // NaN if absent
  // Waits (polling the probe) until `done` holds; false after timeout_s.
  bool waitFor(const std::function<bool(const nlohmann::json&)>& done, double timeout_s);
  bool waitForText(const std::string& key, const std::string& contains, double timeout_s);
  // Waits until the probe shows `frames` frames newer than now (the UI has caught up).
  void waitFrames(int frames = 3);
  // The rectangle {x0, y0, x1, y1} of the widget labelled `name`, waiting for it to be drawn;
  // throws when it is not within 10 s.
  std::array<double, 4> item(const std::string& name);

  // Scrolls the wheel over the widget's column until it is wholly on the screen, as a person
  // scrolls to a button below the fold; returns its rectangle then.
  std::array<double, 4> reveal(const std::string& name);
  // Real input (xdotool) at the widget's centre (revealed first), or at a point of the screen.
  void click(const std::string& name);
  void clickAt(double x, double y);
  void drag(double x0, double y0, double x1, double y1);
  void key(const std::string& keys);        // xdotool key names: "p", "ctrl+plus", "Escape"
  void type(const std::string& text);
  void moveTo(double x, double y);
  // Replaces the text of the input field labelled `name`: a click selects it all (the panels'
  // fields select on click or Ctrl+A), typing replaces it, Return confirms.
  void typeInto(const std::string& name, const std::string& text);
  // Chooses `option` in the combo box labelled `combo` (engine/ui/src/widgets.hpp): opens it,
  // clicks the option, and checks the combo shows it; true when it does. A click the X server
  // delivered while the list was still opening is tried again (at most three times).
  bool choose(const std::string& combo, const std::string& option);

  std::filesystem::path screenshot(const std::string& name);  // a PNG of the whole screen in dir
  static Rgb meanColour(const std::filesystem::path& png, int x, int y, int w, int h);

  // Closes the window with Escape, as a person would, and returns the viewer's exit status
  // (-1 when it had to be killed).
  int close();
  std::string log() const;  // what the viewer printed so far
  std::string display() const { return display_; }

 private:
  void xdotool(const std::string& arguments) const;
  void movePointer(double x, double y);
  std::filesystem::path dir_;
  std::string display_;
  int width_ = 0, height_ = 0;
  pid_t xvfb_ = -1, viewer_ = -1;
  std::optional<int> exit_status_;
  std::optional<std::array<long, 2>> pointer_;  // where movePointer left it
};

}  // namespace armtracker::test
