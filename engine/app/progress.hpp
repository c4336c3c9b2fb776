#pragma once
// Progress of long work (bench arm's trials, tracking a long recording) as one line on stderr,
// "bench arm: trial 12/72", redrawn in place and erased at the end, only while stderr is a
// terminal: a pipe or a file (the tests, a log) gets exactly what it would get without it.
#include <chrono>
#include <cstddef>
#include <string>

namespace armtracker::cli {

class Progress {
 public:
  // `what` leads the line ("bench arm: trial"); `total` is the count that ends the work.
  Progress(std::string what, std::size_t total);
  ~Progress();  // erases the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` of the total so far. Redrawn at most every kRedrawInterval (the first time at once),
  // so a per-sample call costs a clock read.
  void update(std::size_t done);
  // Erases the line so that a row can go to stdout on the same terminal; the next update
  // redraws it.
  void clear();

 private:
  static constexpr std::chrono::milliseconds kRedrawInterval{100};
  std::string what_;
  std::size_t total_;
  bool terminal_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point next_draw_{};
};

}  // namespace armtracker::cli
