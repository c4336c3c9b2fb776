#pragma once
// A viewer frame laid out as the window shows it: the 3-D view in [0, view width) and the
// panels' column beside it (ui::panelRect), never over it. Shared by the window, the headless
// viewer and `screenshot --panels`, so the three lay a frame out alike.
#include <memory>

#include "armtracker/gfx/render_target.hpp"
#include "armtracker/ui/panels.hpp"

namespace armtracker::cli {

struct DockedLayout {
  int view_width_px = 0;    // the 3-D view's width in framebuffer pixels
  float view_width = 0.0f;  // ... in window coordinates (ImGui's): the banner and status bar span it
};
// Window and framebuffer sizes differ on a HiDPI screen; headless they are the same.
DockedLayout dockedLayout(bool panels, const ui::PanelLayout& layout, int framebuffer_width, int window_width,
                          int window_height);
// The 3-D view's target at this size (4× MSAA), remade only when the size changed.
void fitViewTarget(std::unique_ptr<gfx::RenderTarget>& target, int width, int height);
// The view's resolved image at the left of the frame, the panels' background beside it, and
// the frame left bound for the UI: headless `frame`'s resolved image (frame.readPixels() then
// reads the whole frame), or with nullptr the window's framebuffer, width × height pixels.
void placeView(const gfx::RenderTarget& view, const gfx::RenderTarget* frame, int width, int height);

}  // namespace armtracker::cli
