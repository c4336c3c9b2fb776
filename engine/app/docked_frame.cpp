#include "docked_frame.hpp"

#include <algorithm>
#include <cmath>

namespace armtracker::cli {

DockedLayout dockedLayout(bool panels, const ui::PanelLayout& layout, int framebuffer_width, int window_width,
                          int window_height) {
  if (!panels || window_width <= 0) return {framebuffer_width, static_cast<float>(window_width)};
  const float view_width = ui::panelRect(window_width, window_height, layout).x;
  const double pixels_per_unit = static_cast<double>(framebuffer_width) / window_width;
  const int view_width_px = std::clamp(static_cast<int>(std::lround(view_width * pixels_per_unit)), 1, framebuffer_width);
  return {view_width_px, view_width};
}

void fitViewTarget(std::unique_ptr<gfx::RenderTarget>& target, int width, int height) {
  if (!target || target->width() != width || target->height() != height) {
    target = std::make_unique<gfx::RenderTarget>(width, height, 4);
  }
}

void placeView(const gfx::RenderTarget& view, const gfx::RenderTarget* frame, int width, int height) {
  // ImGui's dark style's window background (sRGB), under the panels' column.
  gfx::composeView(view, frame, width, height, glm::vec3(0.06f));
}

}  // namespace armtracker::cli
