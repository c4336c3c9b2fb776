// The history database's schema: made on a new file, migrated from version 1, files refused.
#include <doctest/doctest.h>

#include "armtracker/history/history.hpp"
#include "cli/cli_support.hpp"
#include "history/history_support.hpp"

using armtracker::test::fileBytes;
using armtracker::test::RawDb;
using armtracker::test::reachSession;
using armtracker::test::TempDir;
namespace history = armtracker::history;
namespace exercise = armtracker::exercise;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string refusal(const std::filesystem::path& file, history::Connection::Open open = history::Connection::Open::kCreate) {
  try {
    history::HistoryDb db(file, open);
  } catch (const history::HistoryError& e) {
    return e.what();
  }
  return "(opened)";
}

// Version 1 as the first armtracker with a history wrote it (history.hpp), built by hand so
// that the test does not depend on the migration code it checks.
void writeVersion1(const std::filesystem::path& file) {
  RawDb raw(file);
  raw.exec(
      "CREATE TABLE sessions (id INTEGER PRIMARY KEY, patient TEXT NOT NULL, started_at TEXT NOT NULL,"
      " exercise TEXT NOT NULL, level INTEGER NOT NULL, duration_s REAL NOT NULL, score INTEGER NOT NULL,"
      " report_dir TEXT NOT NULL);"
      "INSERT INTO sessions (patient, started_at, exercise, level, duration_s, score, report_dir) VALUES"
      " ('P-01', '2024-03-01T09:00:00Z', 'rom', 1, 61.5, 0, '/r/1'),"
      " ('P-01', '2024-03-08T09:30:00Z', 'reach', 3, 75.25, 480, '/r/2'),"
      " ('P-02', '2024-03-02T10:00:00Z', 'path', 2, 30.0, 55, '/r/3');"
      "PRAGMA user_version = 1;");
}

}  // namespace

TEST_CASE("history schema: a new file gets the current version, WAL, both tables, and its directory") {
  TempDir dir;
  const auto file = dir / "new" / "deeper" / "history.sqlite";
  { history::HistoryDb db(file); }
  RawDb raw(file);
  CHECK(raw.integer("PRAGMA user_version") == history::kSchemaVersion);
  CHECK(raw.text("PRAGMA journal_mode") == "wal");
  CHECK(raw.integer("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name IN ('sessions', 'reach_targets')") == 2);
  CHECK(raw.integer("SELECT count(*) FROM pragma_table_info('sessions') WHERE name = 'flexion_max_deg'") == 1);
  CHECK(raw.integer("SELECT count(*) FROM sqlite_master WHERE type = 'index' AND name = 'sessions_by_patient'") == 1);
}

TEST_CASE("history schema: a session reads back as written, field by field") {
  TempDir dir;
  history::HistoryDb db(dir / "h.sqlite");
  history::SessionRecord path = reachSession("P-01", "2024-05-02T08:00:00Z", 0);
  path.kind = exercise::ExerciseKind::kPathFollowing;
  path.details->shape = exercise::PathShape::kFigureEight;
  path.details->movement = exercise::RomMovement::kElbowFlexion;
  path.details->path = history::PathResult{1.25, 0.021, 0.064, 0.875, 0.04};
  const history::SessionRecord reach = reachSession("P-01", "2024-05-01T08:00:00Z", 5);
  const std::int64_t reach_id = db.addSession(reach);
  const std::int64_t path_id = db.addSession(path);
  CHECK(path_id != reach_id);

  const auto sessions = db.lastSessions("P-01");
  REQUIRE(sessions.size() == 2);
  const history::SessionRecord& p = sessions[0];  // newest first
  const history::SessionRecord& r = sessions[1];
  CHECK(p.id == path_id);
  CHECK(r.id == reach_id);
  CHECK(r.patient == "P-01");
  CHECK(r.started_at == reach.started_at);
  CHECK(r.kind == exercise::ExerciseKind::kReach);
  CHECK(r.level == 2);
  CHECK(r.duration_s == reach.duration_s);
  CHECK(r.score == reach.score);
  CHECK(r.report_dir == reach.report_dir);
  REQUIRE(r.details);
  CHECK(r.details->seed == 7);
  CHECK(r.details->geometry.side == armtracker::ArmSide::kLeft);
  CHECK(r.details->geometry.upper_arm_length_m == 0.31);
  CHECK(r.details->geometry.forearm_length_m == 0.26);
  CHECK(r.details->samples == reach.details->samples);
  CHECK(r.details->flexion_max_deg == reach.details->flexion_max_deg);
  CHECK(r.details->extension_max_deg == 20.5);
  CHECK(r.details->abduction_max_deg == 80.25);
  CHECK(r.details->adduction_max_deg == 5.0);
  CHECK(r.details->elbow_flexion_max_deg == 130.0);
  CHECK(r.details->elbow_flexion_min_deg == 10.0);
  CHECK_FALSE(r.details->path);
  REQUIRE(r.details->reach.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) {
    CAPTURE(i);
    CHECK(r.details->reach[i].target == reach.details->reach[i].target);
    CHECK(r.details->reach[i].reach_time_s == reach.details->reach[i].reach_time_s);  // target 3 missed: empty
    CHECK(r.details->reach[i].points == reach.details->reach[i].points);
  }
  REQUIRE(p.details);
  CHECK(p.kind == exercise::ExerciseKind::kPathFollowing);
  CHECK(p.details->shape == exercise::PathShape::kFigureEight);
  CHECK(p.details->movement == exercise::RomMovement::kElbowFlexion);
  REQUIRE(p.details->path);
  CHECK(p.details->path->length_m == 1.25);
  CHECK(p.details->path->rms_deviation_m == 0.021);
  CHECK(p.details->path->max_deviation_m == 0.064);
  CHECK(p.details->path->within_fraction == 0.875);
  CHECK(p.details->path->tolerance_m == 0.04);
  CHECK(p.details->reach.empty());
}

TEST_CASE("history schema: version 1 migrates to the current version, keeping its sessions") {
  TempDir dir;
  const auto file = dir / "old.sqlite";
  writeVersion1(file);
  {
    history::HistoryDb db(file);
    const auto p1 = db.lastSessions("P-01");
    REQUIRE(p1.size() == 2);
    CHECK(p1[0].started_at == "2024-03-08T09:30:00Z");
    CHECK(p1[0].kind == exercise::ExerciseKind::kReach);
    CHECK(p1[0].level == 3);
    CHECK(p1[0].duration_s == 75.25);
    CHECK(p1[0].score == 480);
    CHECK(p1[0].report_dir == "/r/2");
    CHECK_FALSE(p1[0].details);  // version 1 kept the totals only
    CHECK(p1[1].kind == exercise::ExerciseKind::kRangeOfMotion);
    CHECK(p1[1].duration_s == 61.5);
    const auto p2 = db.lastSessions("P-02");
    REQUIRE(p2.size() == 1);
    CHECK(p2[0].kind == exercise::ExerciseKind::kPathFollowing);
    CHECK(p2[0].score == 55);
    // A new session beside the migrated ones has everything.
    db.addSession(reachSession("P-01", "2024-04-01T09:00:00Z", 4));
    const auto now = db.lastSessions("P-01");
    REQUIRE(now.size() == 3);
    REQUIRE(now[0].details);
    CHECK(now[0].details->reach.size() == 4);
    CHECK(now[2].started_at == "2024-03-01T09:00:00Z");
  }
  RawDb raw(file);
  CHECK(raw.integer("PRAGMA user_version") == history::kSchemaVersion);
  CHECK(raw.text("PRAGMA journal_mode") == "wal");
  CHECK(raw.integer("SELECT count(*) FROM sessions") == 4);
  CHECK(raw.integer("SELECT count(*) FROM sessions WHERE samples IS NULL") == 3);
  CHECK(raw.text("PRAGMA integrity_check") == "ok");
  // Opened again at the current version, nothing is migrated twice.
  history::HistoryDb again(file);
  CHECK(again.lastSessions("P-01").size() == 3);
}

TEST_CASE("history: lastSessions gives one patient's newest N, newest first") {
  TempDir dir;
  history::HistoryDb db(dir / "h.sqlite");
  // Added out of time order: the order is by started_at, not by insertion.
  for (const char* t : {"2024-01-03T10:00:00Z", "2024-01-01T10:00:00Z", "2024-01-05T10:00:00Z", "2024-01-02T10:00:00Z"}) {
    db.addSession(reachSession("A", t, 2));
  }
  db.addSession(reachSession("B", "2024-01-09T10:00:00Z", 2));
  const auto last2 = db.lastSessions("A", 2);
  REQUIRE(last2.size() == 2);
  CHECK(last2[0].started_at == "2024-01-05T10:00:00Z");
  CHECK(last2[1].started_at == "2024-01-03T10:00:00Z");
  const auto all = db.lastSessions("A");
  REQUIRE(all.size() == 4);
  CHECK(all[3].started_at == "2024-01-01T10:00:00Z");
  for (const auto& r : all) CHECK(r.patient == "A");
  CHECK(db.lastSessions("A", 0).empty());
  CHECK(db.lastSessions("nobody").empty());
}

TEST_CASE("history: a file that is not ours is refused, named, and left as it was") {
  TempDir dir;
  SUBCASE("not SQLite") {
    const auto file = dir.write("garbage.sqlite", std::string(4096, 'x'));
    const std::string message = refusal(file);
    CHECK(contains(message, file.string()));
    CHECK(contains(message, "expected an armtracker history database"));
    CHECK(fileBytes(file) == std::string(4096, 'x'));
  }
  SUBCASE("a newer schema") {
    const auto file = dir / "newer.sqlite";
    { RawDb(file).exec("CREATE TABLE sessions (id INTEGER PRIMARY KEY, future TEXT); PRAGMA user_version = 3;"); }
    const std::string before = fileBytes(file);
    const std::string message = refusal(file);
    CHECK(contains(message, file.string() + ": schema version 3 is newer than this armtracker knows, expected version 2 or older"));
    CHECK(fileBytes(file) == before);
    CHECK_FALSE(std::filesystem::exists(file.string() + "-wal"));
  }
  SUBCASE("another program's SQLite") {
    const auto file = dir / "other.sqlite";
    { RawDb(file).exec("CREATE TABLE photos (id INTEGER PRIMARY KEY);"); }
    const std::string before = fileBytes(file);
    const std::string message = refusal(file);
    CHECK(contains(message, file.string() + ": an SQLite database with 1 schema objects but no armtracker schema version"));
    CHECK(fileBytes(file) == before);
  }
  SUBCASE("a directory that cannot be made") {
    const auto blocker = dir.write("plain-file", "x");
    const auto file = blocker / "sub" / "history.sqlite";
    const std::string message = refusal(file);
    CHECK(contains(message, file.string() + ": cannot create the directory " + (blocker / "sub").string()));
    CHECK(contains(message, "expected a directory the history database can be written in"));
    CHECK(fileBytes(blocker) == "x");
  }
  SUBCASE("a missing file where one must exist") {
    const auto file = dir / "missing.sqlite";
    CHECK(contains(refusal(file, history::Connection::Open::kExisting), file.string() + ": no such history database"));
    CHECK_FALSE(std::filesystem::exists(file));
  }
}

TEST_CASE("history: patient IDs") {
  for (const char* good : {"P-0042", "a.b_c", "x"}) CHECK_NOTHROW(history::validatePatientId(good));
  for (const std::string& bad : {std::string(), std::string("two words"), std::string("<b>"), std::string(65, 'a')}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH_AS(history::validatePatientId(bad),
                         ("patient ID '" + bad + "': expected 1 to 64 of A-Z a-z 0-9 . _ -").c_str(), std::invalid_argument);
  }
}

TEST_CASE("history: a session's record from its summary, and its line") {
  exercise::ExerciseSummary s;
  s.config.kind = exercise::ExerciseKind::kReach;
  s.config.level = 3;
  s.config.seed = 9;
  s.samples = 1200;
  s.duration_s = 12.0;
  s.score = 150;
  s.rom.flexion_max_deg = 91.25;
  s.rom.abduction_max_deg = 44.5;
  s.rom.elbow_flexion_max_deg = 120.0;
  exercise::ReachTargetResult touched;
  touched.shown_t_s = 1.0;
  touched.entered_t_s = 3.5;
  touched.touched_t_s = 4.0;
  touched.ended_t_s = 4.0;
  touched.points = 80;
  exercise::ReachTargetResult missed;  // entered but let go before the hold: no reach time
  missed.shown_t_s = 4.0;
  missed.entered_t_s = 5.0;
  missed.ended_t_s = 14.0;
  exercise::ReachTargetResult fast = touched;
  fast.entered_t_s = 1.5;
  fast.points = 70;
  s.targets = {touched, missed, fast};
  const history::SessionRecord r = history::sessionRecord("P-7", "2024-06-01T12:00:00Z", s, "/tmp/report");
  CHECK(r.level == 3);
  CHECK(r.score == 150);
  REQUIRE(r.details);
  CHECK(r.details->seed == 9);
  REQUIRE(r.details->reach.size() == 3);
  CHECK(r.details->reach[0].reach_time_s == 2.5);
  CHECK_FALSE(r.details->reach[1].reach_time_s);
  CHECK(r.details->reach[2].target == 3);
  const auto times = history::reachTimes(*r.details);
  REQUIRE(times);
  CHECK(times->mean_s == doctest::Approx(1.5));  // (2.5 + 0.5) / 2, rounding only
  CHECK(times->slowest_s == 2.5);
  CHECK(history::sessionLine(r) ==
        "2024-06-01T12:00:00Z  reach  level 3    12.0 s  score  150  max flexion  91.2 deg  abduction  44.5 deg"
        "  elbow flexion 120.0 deg  reach time mean 1.50 s, slowest 2.50 s (2/3 touched)");
  history::SessionRecord totals = r;
  totals.details.reset();
  CHECK(history::sessionLine(totals) ==
        "2024-06-01T12:00:00Z  reach  level 3    12.0 s  score  150  (totals only: recorded by schema version 1)");
}

TEST_CASE("history: the default file follows XDG_DATA_HOME, else HOME") {
  const char* old_xdg = std::getenv("XDG_DATA_HOME");
  const std::string saved_xdg = old_xdg ? old_xdg : "";
  ::setenv("XDG_DATA_HOME", "/data/x", 1);
  CHECK(history::defaultHistoryPath() == "/data/x/armtracker/history.sqlite");
  ::setenv("XDG_DATA_HOME", "relative/ignored", 1);  // the XDG spec: relative paths are invalid
  CHECK(history::defaultHistoryPath() == std::filesystem::path(std::getenv("HOME")) / ".local/share/armtracker/history.sqlite");
  if (old_xdg) {
    ::setenv("XDG_DATA_HOME", saved_xdg.c_str(), 1);
  } else {
    ::unsetenv("XDG_DATA_HOME");
  }
}
