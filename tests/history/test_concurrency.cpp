// The history database shared between processes (fork): a reader beside a writer, and a
// writer killed with SIGKILL in the middle of a session's transaction.
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>

#include "armtracker/history/history.hpp"
#include "cli/cli_support.hpp"
#include "history/history_support.hpp"

using armtracker::test::RawDb;
using armtracker::test::reachSession;
using armtracker::test::TempDir;
namespace history = armtracker::history;

namespace {

// One byte through a pipe, to step two processes in turn.
bool signalOther(int fd) {
  const char byte = 1;
  return ::write(fd, &byte, 1) == 1;
}

bool awaitOther(int fd) {
  char byte = 0;
  return ::read(fd, &byte, 1) == 1;
}

// A forked child, killed and reaped if a failing check leaves the test early, so that no
// process outlives the suite.
class Child {
 public:
  Child() : pid_(::fork()) { REQUIRE(pid_ >= 0); }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool inChild() const { return pid_ == 0; }
  pid_t pid() const { return pid_; }
  // waitpid's status.
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    reaped_ = true;
    return status;
  }
  int exitCode() {
    const int status = wait();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_;
  bool reaped_ = false;
};

std::string timeOf(int i) {
  char text[32];
  std::snprintf(text, sizeof text, "2024-02-01T10:%02d:%02dZ", i / 60, i % 60);
  return text;
}

// A child reports through its exit status; doctest's macros belong to the parent.
enum ChildExit { kChildOk = 0, kChildWrongCount = 10, kChildTorn = 11, kChildThrew = 12, kChildTimedOut = 13 };

}  // namespace

TEST_CASE("history concurrency: a writer commits while another process holds a read snapshot") {
  TempDir dir;
  const auto file = dir / "h.sqlite";
  { history::HistoryDb(file).addSession(reachSession("P", timeOf(0), 2)); }
  int to_parent[2], to_child[2];
  REQUIRE(::pipe(to_parent) == 0);
  REQUIRE(::pipe(to_child) == 0);
  Child child;
  if (child.inChild()) {
    int code = kChildOk;
    try {
      history::HistoryDb db(file);
      const auto count = [&] {
        history::Statement s(db.connection(), "SELECT count(*) FROM sessions");
        s.step();
        return s.integer(0);
      };
      {
        history::Transaction snapshot(db.connection(), history::Transaction::Kind::kRead);
        if (count() != 1) code = kChildWrongCount;
        signalOther(to_parent[1]);
        awaitOther(to_child[0]);
        if (count() != 1) code = kChildWrongCount;  // still its snapshot, after the other's commit
        snapshot.commit();
      }
      if (db.lastSessions("P").size() != 2) code = kChildWrongCount;
    } catch (const std::exception&) {
      code = kChildThrew;
    }
    ::_exit(code);
  }
  ::close(to_parent[1]);  // a child that dies early gives end of file, not a hang
  REQUIRE(awaitOther(to_parent[0]));
  history::HistoryDb db(file);
  // In WAL mode the commit does not wait for the reader; with a rollback journal it would wait
  // for the reader's shared lock until the busy timeout and fail.
  const auto start = std::chrono::steady_clock::now();
  db.addSession(reachSession("P", timeOf(1), 3));
  const double commit_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  signalOther(to_child[1]);
  CHECK(child.exitCode() == kChildOk);
  CHECK(commit_s < 0.5 * history::Connection::kBusyTimeout_ms / 1000.0);
}

TEST_CASE("history concurrency: a reader in another process sees whole sessions while one writes") {
  TempDir dir;
  const auto file = dir / "h.sqlite";
  { history::HistoryDb create(file); }
  constexpr int kSessions = 60;
  int ready[2], report[2];
  REQUIRE(::pipe(ready) == 0);
  REQUIRE(::pipe(report) == 0);
  Child child;
  if (child.inChild()) {
    int code = kChildTimedOut;
    int partial_reads = 0;  // reads that saw some but not all sessions: the write was under way
    try {
      history::HistoryDb db(file);
      signalOther(ready[1]);
      std::size_t seen = 0;
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
      while (std::chrono::steady_clock::now() < give_up) {
        const auto sessions = db.lastSessions("P");
        if (sessions.size() < seen) {
          code = kChildWrongCount;
          break;
        }
        seen = sessions.size();
        bool whole = true;
        for (const auto& r : sessions) {
          // reachSession's duration is 40 s + its target count: every target row is there.
          whole = whole && r.details && static_cast<double>(r.details->reach.size()) == r.duration_s - 40.0;
        }
        if (!whole) {
          code = kChildTorn;
          break;
        }
        if (seen > 0 && seen < kSessions) ++partial_reads;
        if (seen == kSessions) {
          code = kChildOk;
          break;
        }
      }
    } catch (const std::exception&) {
      code = kChildThrew;
    }
    const bool sent = ::write(report[1], &partial_reads, sizeof partial_reads) == sizeof partial_reads;
    ::_exit(sent ? code : kChildThrew);
  }
  ::close(ready[1]);
  ::close(report[1]);
  REQUIRE(awaitOther(ready[0]));
  history::HistoryDb db(file);
  for (int i = 0; i < kSessions; ++i) {
    db.addSession(reachSession("P", timeOf(i), i % 7 + 1));
    ::usleep(3000);  // gives the reader turns between commits
  }
  int partial_reads = 0;
  REQUIRE(::read(report[0], &partial_reads, sizeof partial_reads) == sizeof partial_reads);
  CHECK(child.exitCode() == kChildOk);
  MESSAGE("reads during the writes: ", partial_reads);
  CHECK(partial_reads > 0);
}

namespace {

// Installed in the writer's connection for its last session: after `kRowsBeforeKill` target
// rows are inserted (inside addSession's transaction) it tells the parent and waits to be
// killed.
constexpr int kRowsBeforeKill = 2800;  // of 3000: many more pages of rows and key than the 10-page cache holds
int g_kill_fd = -1;
int g_rows = 0;

void awaitKillAfterRows(void*, int, const char*, const char* table, sqlite3_int64) {
  if (std::string(table) != "reach_targets" || ++g_rows < kRowsBeforeKill) return;
  signalOther(g_kill_fd);
  for (;;) ::pause();
}

}  // namespace

TEST_CASE("history concurrency: a writer killed inside its transaction loses only that session") {
  TempDir dir;
  const auto file = dir / "h.sqlite";
  const std::filesystem::path wal = file.string() + "-wal";
  constexpr int kCommitted = 5;
  int to_parent[2];
  REQUIRE(::pipe(to_parent) == 0);
  Child child;
  if (child.inChild()) {
    try {
      history::HistoryDb db(file);
      for (int i = 0; i < kCommitted; ++i) db.addSession(reachSession("P", timeOf(i), 4));
      signalOther(to_parent[1]);
      // A small page cache makes SQLite spill the unfinished transaction into the WAL file,
      // so the kill leaves uncommitted frames on disk for recovery to ignore.
      db.connection().exec("PRAGMA cache_size = 10", "shrinking the cache");
      g_kill_fd = to_parent[1];
      sqlite3_update_hook(db.connection().handle(), awaitKillAfterRows, nullptr);
      db.addSession(reachSession("P", timeOf(kCommitted), 3000));
    } catch (const std::exception&) {
    }
    ::_exit(kChildThrew);  // only reached if the hook never fired
  }
  ::close(to_parent[1]);
  REQUIRE(awaitOther(to_parent[0]));
  const auto committed_wal_bytes = std::filesystem::file_size(wal);
  REQUIRE(awaitOther(to_parent[0]));
  const auto killed_wal_bytes = std::filesystem::file_size(wal);
  REQUIRE(::kill(child.pid(), SIGKILL) == 0);
  const int status = child.wait();
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);
  // Whether the half-written session's pages reached the WAL before the kill is SQLite's
  // choice (a cache spill); the checks below hold either way, so this is said, not required.
  WARN_MESSAGE(killed_wal_bytes > committed_wal_bytes, "the unfinished transaction did not spill into the WAL this time");

  history::HistoryDb db(file);
  const auto sessions = db.lastSessions("P");
  REQUIRE(sessions.size() == kCommitted);
  for (const auto& r : sessions) {
    REQUIRE(r.details);
    CHECK(r.details->reach.size() == 4);
  }
  RawDb raw(file);
  CHECK(raw.text("PRAGMA integrity_check") == "ok");
  CHECK(raw.integer("SELECT count(*) FROM reach_targets") == 4 * kCommitted);
  // The file takes new sessions after the crash.
  db.addSession(reachSession("P", timeOf(kCommitted + 1), 2));
  CHECK(db.lastSessions("P").size() == kCommitted + 1);
}
