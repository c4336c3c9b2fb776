#pragma once
// An offscreen colour + depth target: multisampled (anti-aliasing) with an sRGB colour
// buffer, resolved into a single-sample sRGB texture that can be read back as 8-bit sRGB.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "armtracker/gfx/gl_handles.hpp"

namespace armtracker::gfx {

struct Image8 {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // rows top to bottom, sRGB-encoded

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

// A pixel rectangle, GL's way round: origin bottom left, x1 and y1 exclusive.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

class RenderTarget {
 public:
  RenderTarget(int width, int height, int samples);  // samples 1 = no MSAA; throws GfxError

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }  // as the driver made them: it may round up
  GLuint multisampledFramebuffer() const { return msaa_fbo_.id(); }
  // The single-sample sRGB buffer that resolve() writes and readPixels() reads; a caller may
  // compose into it directly (blitTo from another target, a UI layer) and read that back.
  GLuint resolvedFramebuffer() const { return resolve_fbo_.id(); }
  void bind() const;          // draw into the multisampled buffers
  void resolve() const;       // MSAA -> the single-sample sRGB buffer
  void resolve(const PixelRect& rect) const;  // only that rectangle (clamped to the target)
  // Resolves so far (either kind): who last wrote the resolved image can tell if it is still theirs.
  std::uint64_t resolveCount() const { return resolve_count_; }
  // Into another framebuffer (0 = a window's default framebuffer).
  void blitTo(GLuint framebuffer, int width, int height) const;
  Image8 readPixels() const;  // after resolve(); flipped to rows top to bottom

 private:
  int width_, height_;
  int samples_ = 0;
  mutable std::uint64_t resolve_count_ = 0;
  GlFramebuffer msaa_fbo_;
  GlRenderbuffer msaa_color_, msaa_depth_;
  GlFramebuffer resolve_fbo_;
  GlTexture resolve_color_;
};

// A frame for a UI drawn over it: `frame` (nullptr: the window's default framebuffer, width ×
// height pixels) cleared to `background_srgb` (written as it is), `view`'s resolved image at
// its left, and `frame` left bound with its viewport, so the UI layer draws into it next.
void composeView(const RenderTarget& view, const RenderTarget* frame, int width, int height,
                 const glm::vec3& background_srgb);

}  // namespace armtracker::gfx
