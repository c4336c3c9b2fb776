#pragma once
// A small RAII face on SQLite's C API (Debian's libsqlite3) for the history database:
// Connection owns a sqlite3*, Statement a prepared sqlite3_stmt*, Transaction a BEGIN that
// rolls back unless commit() was called (so an exception or a killed process never leaves half
// a write). Every failure throws HistoryError "FILE: what was being done: SQLite's message",
// and says what was expected where the file is not a usable SQLite database.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace armtracker::history {

// A history database that cannot be opened, read or written; main() exits 2 with its message.
struct HistoryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Connection {
 public:
  // kCreate makes the file (not its directory) when missing; kExisting refuses a missing file.
  enum class Open { kCreate, kExisting };
  // How long a statement waits for another process's lock before failing (sqlite3_busy_timeout).
  static constexpr int kBusyTimeout_ms = 5000;

  Connection(const std::filesystem::path& file, Open open);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Runs statements that return no rows.
  void exec(const char* sql, std::string_view doing);
  [[noreturn]] void fail(std::string_view doing) const;
  sqlite3* handle() const { return db_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Connection& connection, const char* sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters count from 1, as in sqlite3_bind_*.
  Statement& bindInteger(int index, std::int64_t value);
  Statement& bindReal(int index, double value);
  Statement& bindText(int index, std::string_view value);
  Statement& bindNull(int index);
  // true: a row is ready for the column readers; false: the statement is done.
  bool step();
  // Ready to run again with new bindings.
  void reset();

  // Columns count from 0, as in sqlite3_column_*.
  bool isNull(int column) const;
  std::int64_t integer(int column) const;
  double real(int column) const;
  std::string text(int column) const;

 private:
  Connection& connection_;
  sqlite3_stmt* stmt_ = nullptr;
  void check(int rc, const char* doing) const;
};

class Transaction {
 public:
  // kRead: BEGIN DEFERRED, one snapshot for every read inside it (WAL). kWrite: BEGIN
  // IMMEDIATE, the write lock taken at once, so two writers wait (busy timeout) instead of
  // failing halfway with SQLITE_BUSY on the upgrade from a read lock.
  enum class Kind { kRead, kWrite };
  Transaction(Connection& connection, Kind kind);
  ~Transaction();  // ROLLBACK unless committed
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Connection& connection_;
  bool open_ = true;
};

}  // namespace armtracker::history
