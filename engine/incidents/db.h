#pragma once
// Private: the one database interface the incident store is written against, with two
// backends (SQLite in sqlite_backend.cpp, PostgreSQL in pg_backend.cpp). SQL is written in
// the subset both understand, with ?N (or ?) placeholders; the PostgreSQL backend rewrites
// them to $N. Every failure becomes a typed error (store_errors.h).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vigil/incidents/store_errors.h"

namespace vigil::incidents::detail {

// One value of a row or a parameter. Kind is the logical type: PostgreSQL keeps the strings
// Vigil did not make itself as bytea (any byte, also NUL, kept verbatim) and returns them as
// Text; only evidence data is a Blob.
struct Value {
  enum class Kind { Null, Int, Real, Text, Blob };
  Kind kind = Kind::Null;
  std::int64_t i = 0;
  double r = 0.0;
  std::string s;

  Value() = default;
  Value(std::int64_t v) : kind(Kind::Int), i(v) {}
  Value(int v) : kind(Kind::Int), i(v) {}
  Value(bool v) : kind(Kind::Int), i(v ? 1 : 0) {}
  Value(double v) : kind(Kind::Real), r(v) {}
  Value(std::string v) : kind(Kind::Text), s(std::move(v)) {}
  Value(const char* v) : kind(Kind::Text), s(v) {}
  static Value blob(std::string bytes) {
    Value v(std::move(bytes));
    v.kind = Kind::Blob;
    return v;
  }
  static Value optionalInt(const std::optional<std::int64_t>& v) { return v ? Value(*v) : Value(); }
  bool isNull() const { return kind == Kind::Null; }
};

struct Row {
  std::shared_ptr<const std::vector<std::string>> names;
  std::vector<Value> values;
  size_t size() const { return values.size(); }
  const std::string& name(size_t c) const { return (*names)[c]; }
  const Value& operator[](size_t c) const { return values.at(c); }
  std::int64_t integer(size_t c) const;  // Int (or Real truncated); Null: 0
  double real(size_t c) const;
  const std::string& text(size_t c) const;  // Text or Blob bytes; Null: ""
  bool isNull(size_t c) const { return values.at(c).isNull(); }
};

using Params = std::vector<Value>;
using RowHandler = std::function<void(const Row&)>;

// One statement of a batch (Db::batch).
struct Batched {
  std::string sql;
  Params params;
};

class Db {
 public:
  virtual ~Db() = default;
  virtual bool postgres() const = 0;
  // Where it is, for messages (a file path, or the URI without its password).
  virtual std::string where() const = 0;
  // Runs one statement; calls onRow for every row as it arrives. Returns the rows changed.
  virtual std::int64_t query(const std::string& sql, const Params& params, const RowHandler& onRow) = 0;
  // One or more statements without parameters.
  virtual void exec(const std::string& sql) = 0;
  // A write transaction (SQLite: BEGIN IMMEDIATE).
  virtual void begin() = 0;
  virtual void commit() = 0;
  virtual void rollback() noexcept = 0;
  // Serialises audit appends until the transaction ends (PostgreSQL: an advisory lock;
  // SQLite: the write lock BEGIN IMMEDIATE already holds).
  virtual void lockAuditChain() = 0;
  // lockAuditChain as a statement for a batch; none when the transaction's own lock serialises
  // (SQLite).
  virtual std::optional<Batched> auditChainLock() const { return std::nullopt; }

  // Runs `statements` in order in the open transaction; the rows of each. PostgreSQL sends
  // them in one round trip (pipeline mode): each still runs on its own snapshot after the one
  // before has finished, so a lock taken by one holds for the next. The first failure is
  // thrown once every answer is read (the rest did not run; the transaction must roll back).
  virtual std::vector<std::vector<Row>> batch(const std::vector<Batched>& statements);
  // Runs `statements`, then commits: PostgreSQL in one round trip. A failure: nothing is
  // committed (the caller's Tx rolls back).
  virtual void commitAfter(const std::vector<Batched>& statements);

  // Helpers over query().
  std::int64_t run(const std::string& sql, const Params& params = {});
  std::vector<Row> all(const std::string& sql, const Params& params = {});
  // The first row, or false when there is none.
  bool one(const std::string& sql, const Params& params, Row& row);
  std::int64_t scalarInt(const std::string& sql, const Params& params = {});

  // ---- what differs beyond SQL
  // Migrates up to targetVersion; SchemaError for a database that is not Vigil's or newer.
  virtual void openSchema(int targetVersion, const std::string& now) = 0;
  virtual int schemaVersion() = 0;
  // The incidents table has the analysis column (schema 3; evidence files before it do not).
  virtual bool hasAnalysisColumn() = 0;
  // "ok", or what the database's own check found.
  virtual std::string integrityCheck() = 0;
  // The id the next incident gets (inside the write transaction).
  virtual std::int64_t nextIncidentId() = 0;
  // Bytes the log takes, and giving freed space back after a purge.
  virtual std::int64_t sizeBytes() = 0;
  virtual void reclaimSpace() = 0;
  // SQLite only (PRAGMA max_page_count); PostgreSQL throws InputError.
  virtual void setMaxPageCount(std::int64_t pages) = 0;
  // Live changes (PostgreSQL LISTEN/NOTIFY): a socket to watch (-1: none), and the ids of the
  // incidents other connections committed since the last call.
  // PostgreSQL: the bound on one statement (0: none), e.g. lifted for a whole-log verify or
  // copy, whose reads stream for minutes. SQLite: nothing to bound.
  virtual void setStatementTimeout(int /*ms*/) {}
  virtual int changeSocket() { return -1; }
  virtual std::vector<std::int64_t> takeChanges() { return {}; }
};

// A write transaction rolled back by the destructor unless committed.
class Tx {
 public:
  explicit Tx(Db& db) : db_(db) { db_.begin(); }
  ~Tx() {
    if (!done_) db_.rollback();
  }
  void commit() {
    db_.commit();
    done_ = true;
  }
  // The last statements and the commit together (Db::commitAfter).
  void commitAfter(const std::vector<Batched>& statements) {
    db_.commitAfter(statements);
    done_ = true;
  }

 private:
  Db& db_;
  bool done_ = false;
};

// True for a libpq connection URI (postgresql://... or postgres://...).
bool isPostgresUri(const std::string& location);

// The URI without its password (for messages).
std::string redactUri(const std::string& uri);

// Opens (SQLite: creating mode 600) the store's database; busyTimeoutMs bounds lock waits.
std::unique_ptr<Db> openSqlite(const std::string& path, int busyTimeoutMs);
std::unique_ptr<Db> openPostgres(const std::string& uri, int busyTimeoutMs, int statementTimeoutMs = 0);

}  // namespace vigil::incidents::detail
