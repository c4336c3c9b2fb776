#pragma once
// A patient's exercise history: one row per scored session (patient, time, exercise and its
// parameters, the summary's totals and maxima, the report's directory) in an SQLite database,
// by default $XDG_DATA_HOME/armtracker/history.sqlite (docs/exercises.md, "History").
//
// The schema is versioned by PRAGMA user_version and migrated on open, in one transaction:
//   1  the first format: sessions(patient, started_at, exercise, level, duration_s, score,
//      report_dir), the totals only.
//   2  the parameters (seed, movement, shape, arm), samples, repetitions, range-of-motion
//      maxima and path deviation as columns of sessions, and reach_targets (one row per
//      target: reach time, points). A session migrated from version 1 has them NULL.
// A fresh file is made by running every migration from 0, so that path is the one always used.
// The file is in WAL mode, so a second process reads while one writes, with a busy timeout
// for two writers; each session is written in one transaction, so a writer killed halfway
// loses that session only. Errors are HistoryError naming the file (sqlite.hpp).
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "armtracker/exercise/session.hpp"
#include "armtracker/history/sqlite.hpp"

namespace armtracker::history {

inline constexpr int kSchemaVersion = 2;

struct ReachTime {
  int target = 0;                      // 1-based, in the order shown
  std::optional<double> reach_time_s;  // shown to entering the held target; empty = missed
  int points = 0;
};

struct PathResult {
  double length_m = 0.0;
  double rms_deviation_m = 0.0;
  double max_deviation_m = 0.0;
  double within_fraction = 0.0;  // share of samples within tolerance_m, 0..1
  double tolerance_m = 0.0;
};

// What schema version 2 added to a session.
struct SessionDetails {
  unsigned seed = 1;
  exercise::RomMovement movement = exercise::RomMovement::kShoulderFlexion;
  exercise::PathShape shape = exercise::PathShape::kCircle;
  ArmGeometry geometry{};
  int samples = 0;
  int repetitions = 0;
  // The session's range-of-motion maxima (exercise::RomExtremes), deg.
  double flexion_max_deg = 0.0;
  double extension_max_deg = 0.0;
  double abduction_max_deg = 0.0;
  double adduction_max_deg = 0.0;
  double elbow_flexion_max_deg = 0.0;
  double elbow_flexion_min_deg = 0.0;
  std::vector<ReachTime> reach;    // reach: one per target; empty otherwise
  std::optional<PathResult> path;  // path only
};

struct SessionRecord {
  std::int64_t id = 0;      // given by the database; ignored by addSession
  std::string patient;      // validatePatientId
  std::string started_at;   // UTC, ISO 8601 "YYYY-MM-DDTHH:MM:SSZ" (utcTimestamp)
  exercise::ExerciseKind kind = exercise::ExerciseKind::kReach;
  int level = 1;
  double duration_s = 0.0;
  int score = 0;
  std::string report_dir;   // where the session's report was written
  std::optional<SessionDetails> details;  // empty for a session recorded by schema version 1
};

// A patient ID is 1..64 of A-Z a-z 0-9 . _ - (it goes into file listings and the progress
// page); throws std::invalid_argument naming the ID and what was expected.
void validatePatientId(const std::string& patient);
// "YYYY-MM-DDTHH:MM:SSZ".
std::string utcTimestamp(std::chrono::system_clock::time_point time);
SessionRecord sessionRecord(const std::string& patient, const std::string& started_at,
                            const exercise::ExerciseSummary& summary, const std::string& report_dir);
// $XDG_DATA_HOME/armtracker/history.sqlite (an absolute XDG_DATA_HOME only, as the XDG Base
// Directory spec says), else $HOME/.local/share/armtracker/history.sqlite; HistoryError when
// neither is set.
std::filesystem::path defaultHistoryPath();
// One line for `armtracker history`: time, exercise, level, duration, score, and the key
// maxima (shoulder flexion and abduction, elbow flexion; reach times, repetitions or path
// deviation by exercise).
std::string sessionLine(const SessionRecord& session);
// The mean and the slowest reach time over the touched targets; empty when none was touched.
struct ReachTimes {
  double mean_s = 0.0;
  double slowest_s = 0.0;
  int touched = 0;
};
std::optional<ReachTimes> reachTimes(const SessionDetails& details);

class HistoryDb {
 public:
  // kCreate makes the directory and the file when missing. Refuses (HistoryError, the file
  // untouched) a file that is not SQLite, an SQLite file without our schema, and a schema
  // newer than kSchemaVersion; migrates an older one.
  explicit HistoryDb(const std::filesystem::path& file, Connection::Open open = Connection::Open::kCreate);

  // One transaction; returns the new session's id.
  std::int64_t addSession(const SessionRecord& session);
  // The patient's newest `count` sessions (all when empty), newest first, read in one snapshot.
  std::vector<SessionRecord> lastSessions(const std::string& patient, std::optional<std::size_t> count = std::nullopt);

  const std::filesystem::path& file() const { return connection_.file(); }
  // For tests that watch or interrupt a write from inside SQLite (sqlite3_update_hook).
  Connection& connection() { return connection_; }

 private:
  Connection connection_;
};

}  // namespace armtracker::history
