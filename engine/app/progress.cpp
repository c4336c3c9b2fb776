#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace armtracker::cli {

Progress::Progress(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), terminal_(::isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() { clear(); }

void Progress::update(std::size_t done) {
  if (!terminal_) return;
  const auto now = std::chrono::steady_clock::now();
  if (shown_ && now < next_draw_) return;
  next_draw_ = now + kRedrawInterval;
  // "\r" back to the line's start, ESC [K erases what a longer earlier line left to the right.
  std::fprintf(stderr, "\r%s %zu/%zu\033[K", what_.c_str(), done, total_);
  std::fflush(stderr);
  shown_ = true;
}

void Progress::clear() {
  if (!shown_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  shown_ = false;
}

}  // namespace armtracker::cli
