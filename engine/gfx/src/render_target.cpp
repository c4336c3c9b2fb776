#include "armtracker/gfx/render_target.hpp"

#include <algorithm>
#include <string>

namespace armtracker::gfx {
namespace {

void checkComplete(const char* which, int width, int height, int samples) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw GfxError(std::string("render target ") + which + " " + std::to_string(width) + "x" +
                   std::to_string(height) + " (" + std::to_string(samples) + " samples) incomplete: status 0x" +
                   [&] { char b[8]; std::snprintf(b, sizeof b, "%04X", status); return std::string(b); }());
  }
}

}  // namespace

RenderTarget::RenderTarget(int width, int height, int samples) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw GfxError("render target size " + std::to_string(width) + "x" + std::to_string(height) +
                   ": expected 1..16384 on each side");
  }
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(samples, 1, static_cast<int>(max_samples));

  msaa_fbo_ = GlFramebuffer::generate();
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.id());
  msaa_color_ = GlRenderbuffer::generate();
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_SRGB8_ALPHA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_.id());
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples_);
  msaa_depth_ = GlRenderbuffer::generate();
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_.id());
  checkComplete("multisampled", width, height, samples);

  resolve_fbo_ = GlFramebuffer::generate();
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.id());
  resolve_color_ = GlTexture::generate();
  glBindTexture(GL_TEXTURE_2D, resolve_color_.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolve_color_.id(), 0);
  checkComplete("resolve", width, height, 1);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  checkGl("RenderTarget");
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.id());
  glViewport(0, 0, width_, height_);
}

void RenderTarget::resolve() const {
  ++resolve_count_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.id());
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void RenderTarget::resolve(const PixelRect& rect) const {
  const int x0 = std::clamp(rect.x0, 0, width_), x1 = std::clamp(rect.x1, 0, width_);
  const int y0 = std::clamp(rect.y0, 0, height_), y1 = std::clamp(rect.y1, 0, height_);
  ++resolve_count_;
  if (x0 >= x1 || y0 >= y1) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.id());
  glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void RenderTarget::blitTo(GLuint framebuffer, int width, int height) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

Image8 RenderTarget::readPixels() const {
  Image8 image;
  image.width = width_;
  image.height = height_;
  image.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  // GL's rows run bottom to top; images top to bottom.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_ / 2; ++y) {
    std::swap_ranges(image.rgba.begin() + static_cast<std::ptrdiff_t>(y * row),
                     image.rgba.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     image.rgba.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - y) * row));
  }
  return image;
}

void composeView(const RenderTarget& view, const RenderTarget* frame, int width, int height,
                 const glm::vec3& background_srgb) {
  const GLuint framebuffer = frame ? frame->resolvedFramebuffer() : 0;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  // Off, so that the clear writes the sRGB colour as it is and the blit copies sRGB bytes
  // unconverted (a window's framebuffer may be sRGB-capable).
  glDisable(GL_FRAMEBUFFER_SRGB);
  glClearColor(background_srgb.r, background_srgb.g, background_srgb.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  view.blitTo(framebuffer, view.width(), view.height());
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

}  // namespace armtracker::gfx
