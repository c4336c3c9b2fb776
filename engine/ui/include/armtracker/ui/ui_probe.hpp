#pragma once
// The window's test probe (docs/viewer.md, "Driving the real window"): where the panels drew
// their named widgets this frame and what they showed, so that a test driving the real window
// with real input (xdotool under Xvfb) knows where to click, as a person reads the screen, and
// can check what happened. Off unless the environment variable ARMTRACKER_UI_PROBE names a
// file; then each frame's probe replaces that file (written whole, then renamed), as JSON:
//   {"frame": 812, "items": {"Record": [x0, y0, x1, y1], ...}, "texts": {"recording.status": "...", ...}}
// with rectangles in window coordinates (pixels from the top left, as xdotool's).
//
// Panels call item() after a widget and text() for a state; both cost one branch when off.
// The frame loop calls beginFrame() before the panels and endFrame() after them.
#include <string>
#include <string_view>

namespace armtracker::ui::probe {

bool enabled();
void beginFrame();
// The last ImGui item's rectangle, under `name` (its visible label, without any "##id").
void item(std::string_view name);
// A rectangle drawn some other way (a whole window: the banner), in window coordinates.
void rect(std::string_view name, float x0, float y0, float x1, float y1);
void text(std::string_view key, std::string_view value);
void number(std::string_view key, double value);
void endFrame();

}  // namespace armtracker::ui::probe
