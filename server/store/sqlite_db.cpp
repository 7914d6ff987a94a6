#include "server/store/sqlite_db.hpp"

#include <sqlite3.h>

#include <filesystem>
#include <utility>
#include <vector>

namespace flutterlab::store {

namespace {

struct Migration {
  const char* name;  // "001_init.sql": the number is the schema version it brings
  const char* sql;
};

// server/store/migrations/*.sql, embedded at configure time by server/CMakeLists.txt, in order.
const Migration migrations[] = {
#include "server/store/migrations_embedded.inc"
};

[[noreturn]] void fail(sqlite3* db, const std::string& what) {
  throw DatabaseError(what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
}

}  // namespace

namespace {
/// A store that does not exist yet is made under a temporary name, migrated, and only then moved
/// into place, so that the file at `path` is either absent or a whole store: an empty or damaged
/// file there is refused at start (open_existing) instead of being taken for a new store.
void create_store(const std::string& path) {
  const std::string tmp = path + ".new";
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) std::filesystem::remove(tmp + suffix);
  { Database fresh(tmp, Database::create_new); }  // closing checkpoints the WAL into the file
  std::filesystem::rename(tmp, path);
}
}  // namespace

Database::Database(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) create_store(path);
  if (std::filesystem::file_size(path, ec) == 0 && !ec)
    throw DatabaseError("the job store " + path +
                        " exists but is empty (0 bytes): the jobs it held are gone, or it was never written. "
                        "Move it away to start a new store, or put back a copy of it");
  open(path, SQLITE_OPEN_READWRITE);
  // A file that is not a store of ours, or a damaged one, is refused with the reason.
  try {
    exec("PRAGMA schema_version");  // the first read: 'file is not a database' here
    Statement check(*this, "PRAGMA quick_check");
    const std::string verdict = check.step() ? check.column_text(0) : std::string("no answer");
    if (verdict != "ok") throw DatabaseError(verdict);
    Statement tables(*this, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'jobs'");
    if (!tables.step() || tables.column_int(0) != 1 || schema_version() < 1)
      throw DatabaseError("it has no jobs table (not a flutterlab store)");
  } catch (const std::exception& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw DatabaseError("the job store " + path + " cannot be used: " + e.what() +
                        ". Move it away to start a new store, or put back a copy of it");
  }
  configure();
  apply_migrations();
}

Database::Database(const std::string& path, CreateNew) {
  open(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  configure();
  apply_migrations();
}

void Database::configure() {
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=FULL");  // WriteTransaction, Durability
  exec("PRAGMA foreign_keys=ON");
  exec("PRAGMA journal_size_limit=67108864");
}

void Database::open(const std::string& path, int open_flags) {
  const int flags = open_flags | SQLITE_OPEN_FULLMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw DatabaseError("cannot open " + path + ": " + message);
  }
  sqlite3_busy_timeout(db_, 5000);
}

Database::~Database() { sqlite3_close(db_); }

void Database::exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    std::string m = message ? message : "unknown error";
    sqlite3_free(message);
    throw DatabaseError("SQL failed (" + sql.substr(0, 60) + "): " + m);
  }
}

Statement Database::prepare(std::string_view sql) { return Statement(*this, sql); }
std::int64_t Database::last_insert_id() const { return sqlite3_last_insert_rowid(db_); }
int Database::changes() const { return sqlite3_changes(db_); }

int Database::schema_version() {
  Statement s(*this, "PRAGMA user_version");
  return s.step() ? static_cast<int>(s.column_int(0)) : 0;
}

void Database::apply_migrations() {
  std::lock_guard lock(mutex_);
  // Serialise against other processes opening the same file (a worker and a server).
  WriteTransaction tx(*this);
  const int current = schema_version();
  for (const Migration& m : migrations) {
    const int number = std::stoi(std::string(m.name).substr(0, 3));
    if (number <= current) continue;
    exec(m.sql);
    exec("PRAGMA user_version=" + std::to_string(number));
  }
  tx.commit();
}

Statement::Statement(Database& db, std::string_view sql) : db_(&db) {
  if (sqlite3_prepare_v2(db.handle(), sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr) != SQLITE_OK)
    fail(db.handle(), "cannot prepare " + std::string(sql.substr(0, 60)));
}

Statement::~Statement() {
  if (stmt_) sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), stmt_(std::exchange(other.stmt_, nullptr)) {}

Statement& Statement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(stmt_, index, value) != SQLITE_OK) fail(db_->handle(), "bind");
  return *this;
}
Statement& Statement::bind(int index, double value) {
  if (sqlite3_bind_double(stmt_, index, value) != SQLITE_OK) fail(db_->handle(), "bind");
  return *this;
}
Statement& Statement::bind(int index, std::string_view value) {
  if (sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT) !=
      SQLITE_OK)
    fail(db_->handle(), "bind");
  return *this;
}
Statement& Statement::bind_null(int index) {
  if (sqlite3_bind_null(stmt_, index) != SQLITE_OK) fail(db_->handle(), "bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_->handle(), "step");
}

void Statement::run() {
  while (step()) {
  }
}

bool Statement::is_null(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
std::int64_t Statement::column_int(int column) const { return sqlite3_column_int64(stmt_, column); }
double Statement::column_double(int column) const { return sqlite3_column_double(stmt_, column); }
std::string Statement::column_text(int column) const {
  const auto* p = sqlite3_column_text(stmt_, column);
  return p ? std::string(reinterpret_cast<const char*>(p), sqlite3_column_bytes(stmt_, column))
           : std::string();
}
std::optional<std::string> Statement::column_optional_text(int column) const {
  if (is_null(column)) return std::nullopt;
  return column_text(column);
}
std::optional<double> Statement::column_optional_double(int column) const {
  if (is_null(column)) return std::nullopt;
  return column_double(column);
}
std::optional<std::int64_t> Statement::column_optional_int(int column) const {
  if (is_null(column)) return std::nullopt;
  return column_int(column);
}

WriteTransaction::WriteTransaction(Database& db, Durability durability) : db_(db), durability_(durability) {
  if (durability_ == Durability::advisory) db_.exec("PRAGMA synchronous=NORMAL");
  try {
    db_.exec("BEGIN IMMEDIATE");
  } catch (...) {
    restore_full_sync();
    throw;
  }
}
WriteTransaction::~WriteTransaction() {
  if (!done_) {
    try {
      db_.exec("ROLLBACK");
    } catch (...) {  // nothing more to do: the connection rolls back on close
    }
    restore_full_sync();
  }
}
void WriteTransaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
  restore_full_sync();
}
void WriteTransaction::restore_full_sync() {
  if (durability_ != Durability::advisory) return;
  try {
    db_.exec("PRAGMA synchronous=FULL");
  } catch (...) {  // tried again by the next advisory transaction's end; reads are unaffected
  }
}

}  // namespace flutterlab::store
