#pragma once
// Sessions made up for the history tests, and SQLite's C API used directly, to build files
// the way an older armtracker or another program would have, and to inspect what was written.
#include <sqlite3.h>

#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "armtracker/history/history.hpp"

namespace armtracker::test {

// A reach session of `targets` targets: target k (1-based) reached in k * 0.5 s for 60 + k
// points, except that every third one is missed; score = the points' sum.
inline history::SessionRecord reachSession(const std::string& patient, const std::string& started_at, int targets) {
  history::SessionRecord r;
  r.patient = patient;
  r.started_at = started_at;
  r.kind = exercise::ExerciseKind::kReach;
  r.level = 2;
  r.duration_s = 40.0 + targets;
  r.report_dir = "/reports/" + started_at;
  history::SessionDetails d;
  d.seed = 7;
  d.geometry.side = ArmSide::kLeft;
  d.geometry.upper_arm_length_m = 0.31;
  d.geometry.forearm_length_m = 0.26;
  d.samples = 4000 + targets;
  d.flexion_max_deg = 100.0 + targets;
  d.extension_max_deg = 20.5;
  d.abduction_max_deg = 80.25;
  d.adduction_max_deg = 5.0;
  d.elbow_flexion_max_deg = 130.0;
  d.elbow_flexion_min_deg = 10.0;
  for (int k = 1; k <= targets; ++k) {
    const bool missed = k % 3 == 0;
    d.reach.push_back(history::ReachTime{k, missed ? std::nullopt : std::optional<double>(0.5 * k), missed ? 0 : 60 + k});
    r.score += d.reach.back().points;
  }
  r.details = d;
  return r;
}

// A raw connection for building and inspecting files; every failure fails the test.
class RawDb {
 public:
  explicit RawDb(const std::filesystem::path& file) { REQUIRE(sqlite3_open(file.c_str(), &db_) == SQLITE_OK); }
  ~RawDb() { sqlite3_close(db_); }
  RawDb(const RawDb&) = delete;
  RawDb& operator=(const RawDb&) = delete;
  void exec(const std::string& sql) {
    char* error = nullptr;
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error);
    INFO(sql, ": ", error ? error : "");
    sqlite3_free(error);
    REQUIRE(rc == SQLITE_OK);
  }
  std::string text(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    REQUIRE(sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) == SQLITE_OK);
    REQUIRE(sqlite3_step(s) == SQLITE_ROW);
    const unsigned char* t = sqlite3_column_text(s, 0);
    std::string value = t ? reinterpret_cast<const char*>(t) : "NULL";
    sqlite3_finalize(s);
    return value;
  }
  std::int64_t integer(const std::string& sql) { return std::stoll(text(sql)); }

 private:
  sqlite3* db_ = nullptr;
};

inline std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace armtracker::test
