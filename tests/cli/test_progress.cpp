// Progress of long work on stderr (engine/app/progress.hpp): on a real pseudo-terminal the line
// appears and is redrawn in place with '\r'; through a pipe (as these tests read every other
// command) not a byte of it.
#include <doctest/doctest.h>

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace {

using armtracker::test::Result;
using armtracker::test::run;
using armtracker::test::TempDir;

// armtracker with `words` on a fresh pseudo-terminal as its stdin, stdout and stderr: its exit
// status and everything it wrote there.
Result runOnTerminal(const std::vector<std::string>& words) {
  std::vector<std::string> argv_words = {ARMTRACKER_EXE};
  argv_words.insert(argv_words.end(), words.begin(), words.end());
  std::vector<char*> argv;
  for (std::string& word : argv_words) argv.push_back(word.data());
  argv.push_back(nullptr);
  int terminal = -1;
  const pid_t pid = ::forkpty(&terminal, nullptr, nullptr, nullptr);
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::execv(ARMTRACKER_EXE, argv.data());
    ::_exit(127);
  }
  Result r;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(terminal, buffer, sizeof buffer);
    if (n > 0) {
      r.output.append(buffer, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO: the child has closed its side
    }
  }
  ::close(terminal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

TEST_CASE("cli: track shows its progress on a terminal, erased at the end, and writes none to a pipe") {
  TempDir dir;
  const std::string rec = (dir / "long.csv").string();
  REQUIRE(run("simulate --motion reach_forward --seconds 120 --out " + rec).status == 0);
  const std::string arm = (dir / "arm.csv").string();
  const Result tty = runOnTerminal({"track", "--in", rec, "--out", arm});
  INFO(tty.output);
  CHECK(tty.status == 0);
  const std::size_t progress = tty.output.find(rec + ": tracking sample ");
  REQUIRE(progress != std::string::npos);
  REQUIRE(progress > 0);
  CHECK(tty.output[progress - 1] == '\r');  // drawn from the line's start
  // Erased ("\r", ESC [K) right before the summary, which so starts on a clean line.
  const std::size_t tracked = tty.output.find(" samples tracked -> " + arm);
  REQUIRE(tracked != std::string::npos);
  const std::size_t summary = tty.output.rfind(rec + ": ", tracked);
  REQUIRE(summary > progress);
  CHECK(tty.output.compare(summary - 4, 4, "\r\033[K") == 0);

  const Result piped = run("track --in " + rec + " --out " + arm);
  INFO(piped.output);
  CHECK(piped.status == 0);
  CHECK(piped.output.find("tracking sample") == std::string::npos);
  CHECK(piped.output.find('\r') == std::string::npos);
  CHECK(piped.output.find("\033[") == std::string::npos);
}

TEST_CASE("cli: bench arm counts its trials on a terminal, and writes no progress to a pipe") {
  const std::vector<std::string> words = {"bench", "arm", "--suite", "disturbed", "--filter", "madgwick"};
  const Result tty = runOnTerminal(words);
  INFO(tty.output);
  CHECK(tty.status == 0);
  CHECK(tty.output.find("bench arm: trial 1/16") != std::string::npos);
  CHECK(tty.output.find("worst +5 s:") != std::string::npos);

  const Result piped = run("bench arm --suite disturbed --filter madgwick");
  INFO(piped.output);
  CHECK(piped.status == 0);
  CHECK(piped.output.find("bench arm: trial") == std::string::npos);
  CHECK(piped.output.find('\r') == std::string::npos);
}
