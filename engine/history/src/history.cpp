#include "armtracker/history/history.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <system_error>

namespace armtracker::history {
namespace {

namespace fs = std::filesystem;

// kMigrations[v] takes the schema from version v to v + 1 (header). Never edit a released
// step: a database made by it must keep migrating the same way; add a step instead.
constexpr const char* kMigrations[] = {
    // 0 -> 1
    "CREATE TABLE sessions ("
    "  id INTEGER PRIMARY KEY, patient TEXT NOT NULL, started_at TEXT NOT NULL, exercise TEXT NOT NULL,"
    "  level INTEGER NOT NULL, duration_s REAL NOT NULL, score INTEGER NOT NULL, report_dir TEXT NOT NULL);",
    // 1 -> 2
    "ALTER TABLE sessions ADD COLUMN seed INTEGER;"
    "ALTER TABLE sessions ADD COLUMN movement TEXT;"
    "ALTER TABLE sessions ADD COLUMN shape TEXT;"
    "ALTER TABLE sessions ADD COLUMN side TEXT;"
    "ALTER TABLE sessions ADD COLUMN upper_arm_m REAL;"
    "ALTER TABLE sessions ADD COLUMN forearm_m REAL;"
    "ALTER TABLE sessions ADD COLUMN samples INTEGER;"
    "ALTER TABLE sessions ADD COLUMN repetitions INTEGER;"
    "ALTER TABLE sessions ADD COLUMN flexion_max_deg REAL;"
    "ALTER TABLE sessions ADD COLUMN extension_max_deg REAL;"
    "ALTER TABLE sessions ADD COLUMN abduction_max_deg REAL;"
    "ALTER TABLE sessions ADD COLUMN adduction_max_deg REAL;"
    "ALTER TABLE sessions ADD COLUMN elbow_flexion_max_deg REAL;"
    "ALTER TABLE sessions ADD COLUMN elbow_flexion_min_deg REAL;"
    "ALTER TABLE sessions ADD COLUMN path_length_m REAL;"
    "ALTER TABLE sessions ADD COLUMN path_rms_deviation_m REAL;"
    "ALTER TABLE sessions ADD COLUMN path_max_deviation_m REAL;"
    "ALTER TABLE sessions ADD COLUMN path_within_fraction REAL;"
    "ALTER TABLE sessions ADD COLUMN path_tolerance_m REAL;"
    "CREATE TABLE reach_targets ("
    "  session_id INTEGER NOT NULL REFERENCES sessions(id), target INTEGER NOT NULL,"
    "  reach_time_s REAL, points INTEGER NOT NULL, PRIMARY KEY (session_id, target));"
    "CREATE INDEX sessions_by_patient ON sessions(patient, started_at);",
};
static_assert(std::size(kMigrations) == kSchemaVersion);

// The order in which addSession binds (from ?1) and readSession reads (from column 1, after id).
constexpr const char* kSessionColumns =
    "patient, started_at, exercise, level, duration_s, score, report_dir, seed, movement, shape, side,"
    " upper_arm_m, forearm_m, samples, repetitions, flexion_max_deg, extension_max_deg, abduction_max_deg,"
    " adduction_max_deg, elbow_flexion_max_deg, elbow_flexion_min_deg, path_length_m, path_rms_deviation_m,"
    " path_max_deviation_m, path_within_fraction, path_tolerance_m";
constexpr int kSessionColumnCount = 26;
constexpr int kFirstDetailColumn = 8;  // seed

const char* sideName(ArmSide side) { return side == ArmSide::kRight ? "right" : "left"; }

fs::path withDirectory(const fs::path& file, Connection::Open open) {
  const fs::path dir = file.parent_path();
  if (open == Connection::Open::kCreate && !dir.empty()) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
      throw HistoryError(file.string() + ": cannot create the directory " + dir.string() + " (" + ec.message() +
                         "), expected a directory the history database can be written in");
    }
  }
  return file;
}

std::int64_t singleInteger(Connection& connection, const char* sql) {
  Statement s(connection, sql);
  if (!s.step()) connection.fail(std::string("'") + sql + "' gave no row");
  return s.integer(0);
}

// Parses a name the database holds; a value our writer never wrote means the file was edited
// by something else.
template <class Parse>
auto storedName(Connection& connection, const char* column, const std::string& value, Parse parse) {
  try {
    return parse(value);
  } catch (const std::invalid_argument& e) {
    throw HistoryError(connection.file().string() + ": sessions." + column + " = '" + value + "': " + e.what());
  }
}

SessionRecord readSession(Connection& connection, const Statement& s) {
  SessionRecord r;
  r.id = s.integer(0);
  r.patient = s.text(1);
  r.started_at = s.text(2);
  r.kind = storedName(connection, "exercise", s.text(3), [](const std::string& v) { return exercise::parseExerciseKind(v); });
  r.level = static_cast<int>(s.integer(4));
  r.duration_s = s.real(5);
  r.score = static_cast<int>(s.integer(6));
  r.report_dir = s.text(7);
  if (s.isNull(kFirstDetailColumn)) return r;  // recorded by schema version 1
  SessionDetails d;
  d.seed = static_cast<unsigned>(s.integer(8));
  d.movement = storedName(connection, "movement", s.text(9), [](const std::string& v) { return exercise::parseRomMovement(v.c_str()); });
  d.shape = storedName(connection, "shape", s.text(10), [](const std::string& v) { return exercise::parsePathShape(v.c_str()); });
  d.geometry.side = s.text(11) == "left" ? ArmSide::kLeft : ArmSide::kRight;
  d.geometry.upper_arm_length_m = s.real(12);
  d.geometry.forearm_length_m = s.real(13);
  d.samples = static_cast<int>(s.integer(14));
  d.repetitions = static_cast<int>(s.integer(15));
  d.flexion_max_deg = s.real(16);
  d.extension_max_deg = s.real(17);
  d.abduction_max_deg = s.real(18);
  d.adduction_max_deg = s.real(19);
  d.elbow_flexion_max_deg = s.real(20);
  d.elbow_flexion_min_deg = s.real(21);
  if (!s.isNull(22)) d.path = PathResult{s.real(22), s.real(23), s.real(24), s.real(25), s.real(26)};
  r.details = d;
  return r;
}

}  // namespace

void validatePatientId(const std::string& patient) {
  bool ok = !patient.empty() && patient.size() <= 64;
  for (const char c : patient) {
    ok = ok && ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-');
  }
  if (!ok) throw std::invalid_argument("patient ID '" + patient + "': expected 1 to 64 of A-Z a-z 0-9 . _ -");
}

std::string utcTimestamp(std::chrono::system_clock::time_point time) {
  const std::time_t t = std::chrono::system_clock::to_time_t(time);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

SessionRecord sessionRecord(const std::string& patient, const std::string& started_at,
                            const exercise::ExerciseSummary& summary, const std::string& report_dir) {
  SessionRecord r;
  r.patient = patient;
  r.started_at = started_at;
  r.kind = summary.config.kind;
  r.level = summary.config.level;
  r.duration_s = summary.duration_s;
  r.score = summary.score;
  r.report_dir = report_dir;
  SessionDetails d;
  d.seed = summary.config.seed;
  d.movement = summary.config.movement;
  d.shape = summary.config.shape;
  d.geometry = summary.config.geometry;
  d.samples = summary.samples;
  d.repetitions = summary.repetitions;
  d.flexion_max_deg = summary.rom.flexion_max_deg;
  d.extension_max_deg = summary.rom.extension_max_deg;
  d.abduction_max_deg = summary.rom.abduction_max_deg;
  d.adduction_max_deg = summary.rom.adduction_max_deg;
  d.elbow_flexion_max_deg = summary.rom.elbow_flexion_max_deg;
  d.elbow_flexion_min_deg = summary.rom.elbow_flexion_min_deg;
  for (std::size_t i = 0; i < summary.targets.size(); ++i) {
    const exercise::ReachTargetResult& t = summary.targets[i];
    d.reach.push_back(ReachTime{static_cast<int>(i) + 1, t.touched_t_s ? t.reachTime_s() : std::nullopt, t.points});
  }
  if (summary.path) {
    d.path = PathResult{summary.path->length_m, summary.path_stats.rmsDeviation_m(), summary.path_stats.max_deviation_m,
                        summary.path_stats.withinFraction(), summary.tolerance_m};
  }
  r.details = d;
  return r;
}

std::optional<ReachTimes> reachTimes(const SessionDetails& details) {
  ReachTimes times;
  for (const ReachTime& t : details.reach) {
    if (!t.reach_time_s) continue;
    times.mean_s += *t.reach_time_s;
    times.slowest_s = std::max(times.slowest_s, *t.reach_time_s);
    ++times.touched;
  }
  if (times.touched == 0) return std::nullopt;
  times.mean_s /= times.touched;
  return times;
}

std::string sessionLine(const SessionRecord& r) {
  char text[256];
  std::snprintf(text, sizeof text, "%s  %-5s  level %d  %6.1f s  score %4d", r.started_at.c_str(),
                exercise::exerciseKindName(r.kind), r.level, r.duration_s, r.score);
  std::string line = text;
  if (!r.details) return line + "  (totals only: recorded by schema version 1)";
  const SessionDetails& d = *r.details;
  std::snprintf(text, sizeof text, "  max flexion %5.1f deg  abduction %5.1f deg  elbow flexion %5.1f deg",
                d.flexion_max_deg, d.abduction_max_deg, d.elbow_flexion_max_deg);
  line += text;
  switch (r.kind) {
    case exercise::ExerciseKind::kReach: {
      const std::optional<ReachTimes> times = reachTimes(d);
      if (times) {
        std::snprintf(text, sizeof text, "  reach time mean %.2f s, slowest %.2f s (%d/%zu touched)", times->mean_s,
                      times->slowest_s, times->touched, d.reach.size());
      } else {
        std::snprintf(text, sizeof text, "  no target touched (of %zu)", d.reach.size());
      }
      break;
    }
    case exercise::ExerciseKind::kRangeOfMotion:
      std::snprintf(text, sizeof text, "  %d repetitions of %s", d.repetitions, exercise::romMovementName(d.movement));
      break;
    case exercise::ExerciseKind::kPathFollowing:
      std::snprintf(text, sizeof text, "  %s deviation RMS %.1f mm, max %.1f mm", exercise::pathShapeName(d.shape),
                    d.path ? d.path->rms_deviation_m * 1e3 : 0.0, d.path ? d.path->max_deviation_m * 1e3 : 0.0);
      break;
  }
  return line + text;
}

fs::path defaultHistoryPath() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg != nullptr && fs::path(xdg).is_absolute()) return fs::path(xdg) / "armtracker" / "history.sqlite";
  const char* home = std::getenv("HOME");
  if (home != nullptr && *home != '\0') return fs::path(home) / ".local" / "share" / "armtracker" / "history.sqlite";
  throw HistoryError("cannot place the history database: expected XDG_DATA_HOME (an absolute path) or HOME to be set");
}

HistoryDb::HistoryDb(const fs::path& file, Connection::Open open) : connection_(withDirectory(file, open), open) {
  // Checked before anything is written, so a file we refuse is left as it was.
  const std::int64_t version = singleInteger(connection_, "PRAGMA user_version");
  if (version > kSchemaVersion) {
    throw HistoryError(file.string() + ": schema version " + std::to_string(version) +
                       " is newer than this armtracker knows, expected version " + std::to_string(kSchemaVersion) +
                       " or older (use a newer armtracker)");
  }
  if (version == 0) {
    const std::int64_t tables = singleInteger(connection_, "SELECT count(*) FROM sqlite_master");
    if (tables > 0) {
      throw HistoryError(file.string() + ": an SQLite database with " + std::to_string(tables) +
                         " schema objects but no armtracker schema version (user_version 0), expected an armtracker "
                         "history database or a new file");
    }
  }
  {
    Statement wal(connection_, "PRAGMA journal_mode = WAL");
    const std::string mode = wal.step() ? wal.text(0) : "";
    if (mode != "wal") {
      throw HistoryError(file.string() + ": journal mode '" + mode + "', expected wal (readers beside a writer)");
    }
  }
  connection_.exec("PRAGMA foreign_keys = ON", "enabling foreign keys");
  if (version == kSchemaVersion) return;
  Transaction migration(connection_, Transaction::Kind::kWrite);
  // Another process may have migrated between the check above and taking the write lock.
  for (std::int64_t v = singleInteger(connection_, "PRAGMA user_version"); v < kSchemaVersion; ++v) {
    connection_.exec(kMigrations[v], "migrating the schema from version " + std::to_string(v) + " to " + std::to_string(v + 1));
  }
  connection_.exec(("PRAGMA user_version = " + std::to_string(kSchemaVersion)).c_str(), "setting the schema version");
  migration.commit();
}

std::int64_t HistoryDb::addSession(const SessionRecord& r) {
  Transaction write(connection_, Transaction::Kind::kWrite);
  std::string sql = std::string("INSERT INTO sessions (") + kSessionColumns + ") VALUES (?1";
  for (int i = 2; i <= kSessionColumnCount; ++i) sql += ", ?" + std::to_string(i);
  sql += ")";
  Statement s(connection_, sql.c_str());
  s.bindText(1, r.patient).bindText(2, r.started_at).bindText(3, exercise::exerciseKindName(r.kind));
  s.bindInteger(4, r.level).bindReal(5, r.duration_s).bindInteger(6, r.score).bindText(7, r.report_dir);
  if (r.details) {  // else NULL, as for a session that schema version 1 recorded
    const SessionDetails& d = *r.details;
    s.bindInteger(8, d.seed).bindText(9, exercise::romMovementName(d.movement)).bindText(10, exercise::pathShapeName(d.shape));
    s.bindText(11, sideName(d.geometry.side)).bindReal(12, d.geometry.upper_arm_length_m).bindReal(13, d.geometry.forearm_length_m);
    s.bindInteger(14, d.samples).bindInteger(15, d.repetitions);
    s.bindReal(16, d.flexion_max_deg).bindReal(17, d.extension_max_deg).bindReal(18, d.abduction_max_deg);
    s.bindReal(19, d.adduction_max_deg).bindReal(20, d.elbow_flexion_max_deg).bindReal(21, d.elbow_flexion_min_deg);
    if (d.path) {
      s.bindReal(22, d.path->length_m).bindReal(23, d.path->rms_deviation_m).bindReal(24, d.path->max_deviation_m);
      s.bindReal(25, d.path->within_fraction).bindReal(26, d.path->tolerance_m);
    }
  }
  s.step();
  const std::int64_t id = singleInteger(connection_, "SELECT last_insert_rowid()");
  if (r.details) {
    Statement target(connection_, "INSERT INTO reach_targets (session_id, target, reach_time_s, points) VALUES (?1, ?2, ?3, ?4)");
    for (const ReachTime& t : r.details->reach) {
      target.bindInteger(1, id).bindInteger(2, t.target).bindInteger(4, t.points);
      if (t.reach_time_s) target.bindReal(3, *t.reach_time_s);
      target.step();
      target.reset();
    }
  }
  write.commit();
  return id;
}

std::vector<SessionRecord> HistoryDb::lastSessions(const std::string& patient, std::optional<std::size_t> count) {
  // One read transaction: the sessions and their targets from the same snapshot, even while
  // another process commits (WAL).
  Transaction read(connection_, Transaction::Kind::kRead);
  Statement s(connection_, (std::string("SELECT id, ") + kSessionColumns +
                            " FROM sessions WHERE patient = ?1 ORDER BY started_at DESC, id DESC LIMIT ?2")
                               .c_str());
  s.bindText(1, patient).bindInteger(2, count ? static_cast<std::int64_t>(*count) : -1);  // -1: no limit
  std::vector<SessionRecord> sessions;
  while (s.step()) sessions.push_back(readSession(connection_, s));
  Statement targets(connection_, "SELECT target, reach_time_s, points FROM reach_targets WHERE session_id = ?1 ORDER BY target");
  for (SessionRecord& r : sessions) {
    if (!r.details) continue;
    targets.bindInteger(1, r.id);
    while (targets.step()) {
      r.details->reach.push_back(ReachTime{static_cast<int>(targets.integer(0)),
                                           targets.isNull(1) ? std::nullopt : std::optional<double>(targets.real(1)),
                                           static_cast<int>(targets.integer(2))});
    }
    targets.reset();
  }
  read.commit();
  return sessions;
}

}  // namespace armtracker::history
