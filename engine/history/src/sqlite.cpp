#include "armtracker/history/sqlite.hpp"

#include <sqlite3.h>

namespace armtracker::history {

Connection::Connection(const std::filesystem::path& file, Open open) : file_(file) {
  if (open == Open::kExisting && !std::filesystem::exists(file)) {
    throw HistoryError(file.string() + ": no such history database, expected one that `armtracker exercise --patient` wrote");
  }
  const int flags = SQLITE_OPEN_READWRITE | (open == Open::kCreate ? SQLITE_OPEN_CREATE : 0);
  const int rc = sqlite3_open_v2(file.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    // sqlite3_open_v2 gives a handle even when it fails, to carry the message; fail() needs it.
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    throw HistoryError(file.string() + ": cannot open the history database: " + message);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, kBusyTimeout_ms);
}

Connection::~Connection() { sqlite3_close(db_); }

void Connection::exec(const char* sql, std::string_view doing) {
  if (sqlite3_exec(db_, sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail(doing);
}

void Connection::fail(std::string_view doing) const {
  const int code = sqlite3_errcode(db_) & 0xff;  // the primary code of an extended one
  std::string message = file_.string() + ": " + std::string(doing) + ": " + sqlite3_errmsg(db_);
  if (code == SQLITE_NOTADB || code == SQLITE_CORRUPT) {
    message += ", expected an armtracker history database (SQLite)";
  }
  throw HistoryError(message);
}

Statement::Statement(Connection& connection, const char* sql) : connection_(connection) {
  if (sqlite3_prepare_v2(connection.handle(), sql, -1, &stmt_, nullptr) != SQLITE_OK) {
    connection.fail(std::string("preparing '") + sql + "'");
  }
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

void Statement::check(int rc, const char* doing) const {
  if (rc != SQLITE_OK) connection_.fail(std::string(doing) + " for '" + sqlite3_sql(stmt_) + "'");
}

Statement& Statement::bindInteger(int index, std::int64_t value) {
  check(sqlite3_bind_int64(stmt_, index, value), "binding an integer");
  return *this;
}

Statement& Statement::bindReal(int index, double value) {
  check(sqlite3_bind_double(stmt_, index, value), "binding a number");
  return *this;
}

Statement& Statement::bindText(int index, std::string_view value) {
  check(sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT), "binding text");
  return *this;
}

Statement& Statement::bindNull(int index) {
  check(sqlite3_bind_null(stmt_, index), "binding NULL");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  connection_.fail(std::string("running '") + sqlite3_sql(stmt_) + "'");
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::isNull(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
std::int64_t Statement::integer(int column) const { return sqlite3_column_int64(stmt_, column); }
double Statement::real(int column) const { return sqlite3_column_double(stmt_, column); }

std::string Statement::text(int column) const {
  const unsigned char* text = sqlite3_column_text(stmt_, column);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text), sqlite3_column_bytes(stmt_, column)) : "";
}

Transaction::Transaction(Connection& connection, Kind kind) : connection_(connection) {
  connection.exec(kind == Kind::kWrite ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED", "beginning a transaction");
}

Transaction::~Transaction() {
  // A failed ROLLBACK (the connection already rolled back after an I/O error) leaves nothing
  // to undo; a destructor must not throw.
  if (open_) sqlite3_exec(connection_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  connection_.exec("COMMIT", "committing");
  open_ = false;
}

}  // namespace armtracker::history
