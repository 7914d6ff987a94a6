#pragma once
// A thin RAII layer over sqlite3: one connection, prepared statements only, the pragma set of
// docs/design.md 7 on every open, numbered migrations.
//
// A Database is not shared between threads without its mutex: callers lock `mutex()` (JobStore
// does) for the whole of a statement's life or transaction.
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace flutterlab::store {

class DatabaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Statement;

class Database {
 public:
  /// Opens the store at `path`, applies the pragmas and then every pending migration. A path that
  /// does not exist gets a new store; an existing file that is empty, damaged or not a store of
  /// ours is refused (DatabaseError saying so), so that lost jobs are never replaced in silence.
  explicit Database(const std::string& path);
  struct CreateNew {};
  static constexpr CreateNew create_new{};
  /// A new store at `path` (which must not exist), with every migration.
  Database(const std::string& path, CreateNew);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs SQL without parameters (pragmas, migrations, BEGIN/COMMIT).
  void exec(const std::string& sql);
  Statement prepare(std::string_view sql);
  std::int64_t last_insert_id() const;
  int changes() const;
  /// The schema version: the number of the last migration applied.
  int schema_version();

  std::recursive_mutex& mutex() { return mutex_; }
  sqlite3* handle() { return db_; }

 private:
  void open(const std::string& path, int open_flags);
  void configure();
  void apply_migrations();
  sqlite3* db_ = nullptr;
  std::recursive_mutex mutex_;
};

/// A prepared statement; reset and cleared on destruction, so no read stays open (WAL
/// checkpoint starvation).
class Statement {
 public:
  Statement(Database& db, std::string_view sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based, as in SQL's ?1, ?2.
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view value);
  Statement& bind(int index, const char* value) { return bind(index, std::string_view(value)); }
  Statement& bind(int index, const std::string& value) { return bind(index, std::string_view(value)); }
  Statement& bind_null(int index);
  template <class T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bind_null(index);
  }

  /// Steps once: true when a row is available, false when done. Throws DatabaseError.
  bool step();
  /// Steps to completion, for statements that return no rows.
  void run();

  bool is_null(int column) const;
  std::int64_t column_int(int column) const;
  double column_double(int column) const;
  std::string column_text(int column) const;
  std::optional<std::string> column_optional_text(int column) const;
  std::optional<double> column_optional_double(int column) const;
  std::optional<std::int64_t> column_optional_int(int column) const;

 private:
  Database* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// How a transaction's commit is kept. `full` (the default, the connection's synchronous FULL):
/// the WAL is synced at the commit, so an accepted job, a job's end or a recorded result survives
/// a power loss too, not only a crash of the process. `advisory`, for what is written again within
/// seconds (progress, lease renewals): no sync of its own (synchronous NORMAL for that commit; a
/// power loss may take it back, and the next full commit syncs it with its own).
enum class Durability { full, advisory };

/// BEGIN IMMEDIATE ... COMMIT (rollback unless committed). Every transaction that may write takes
/// the write lock up front, so the busy timeout applies.
class WriteTransaction {
 public:
  explicit WriteTransaction(Database& db, Durability durability = Durability::full);
  ~WriteTransaction();
  void commit();

 private:
  void restore_full_sync();
  Database& db_;
  Durability durability_;
  bool done_ = false;
};

}  // namespace flutterlab::store
