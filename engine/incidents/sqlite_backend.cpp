// The incident store's SQLite backend: the embedded default, one file, unchanged format.

#include <sys/stat.h>

#include <stdexcept>

#include "canonical.h"
#include "db.h"
#include "schema.h"
#include "sqlite_db.h"

namespace vigil::incidents::detail {

namespace {

class SqliteDb final : public Db {
 public:
  SqliteDb(sqlite3* db, std::string path, bool owned) : db_(db), path_(std::move(path)), owned_(owned) {}
  ~SqliteDb() override {
    if (owned_) sqlite3_close(db_);
  }
  bool postgres() const override { return false; }
  std::string where() const override { return path_; }

  std::int64_t query(const std::string& sql, const Params& params, const RowHandler& onRow) override {
    Statement q(db_, sql);
    for (size_t k = 0; k < params.size(); ++k) {
      const Value& v = params[k];
      const int i = static_cast<int>(k + 1);
      switch (v.kind) {
        case Value::Kind::Null: q.bindNull(i); break;
        case Value::Kind::Int: q.bind(i, v.i); break;
        case Value::Kind::Real: q.bind(i, v.r); break;
        case Value::Kind::Text: q.bind(i, v.s); break;
        case Value::Kind::Blob: q.bindBlob(i, v.s); break;
      }
    }
    std::shared_ptr<std::vector<std::string>> names;
    while (q.step()) {
      if (!onRow) continue;
      sqlite3_stmt* s = q.raw();
      const int n = sqlite3_column_count(s);
      if (!names) {
        names = std::make_shared<std::vector<std::string>>();
        for (int c = 0; c < n; ++c) names->push_back(sqlite3_column_name(s, c));
      }
      Row row;
      row.names = names;
      row.values.resize(static_cast<size_t>(n));
      for (int c = 0; c < n; ++c) {
        Value& v = row.values[static_cast<size_t>(c)];
        switch (sqlite3_column_type(s, c)) {
          case SQLITE_INTEGER: v = Value(static_cast<std::int64_t>(sqlite3_column_int64(s, c))); break;
          case SQLITE_FLOAT: v = Value(sqlite3_column_double(s, c)); break;
          case SQLITE_NULL: v = Value(); break;
          case SQLITE_BLOB: v = Value::blob(q.blob(c)); break;
          default: v = Value(q.text(c)); break;
        }
      }
      onRow(row);
    }
    return sqlite3_changes(db_);
  }

  void exec(const std::string& sql) override { detail::exec(db_, sql, "writing to the incident database"); }
  void begin() override { detail::exec(db_, "BEGIN IMMEDIATE", "starting a transaction"); }
  void commit() override {
    const int rc = sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK) throwSqlite(db_, rc, "committing to the incident database");
  }
  void rollback() noexcept override { sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr); }
  void lockAuditChain() override {}

  void openSchema(int targetVersion, const std::string& now) override {
    detail::openSchema(db_, path_, false, targetVersion, now);
  }
  int schemaVersion() override { return detail::schemaVersion(db_); }
  bool hasAnalysisColumn() override { return recordColumns(db_) != kRecordColumns; }
  std::string integrityCheck() override { return detail::integrityCheck(db_); }
  std::int64_t nextIncidentId() override {
    // AUTOINCREMENT's counter: ids of purged incidents are never given again.
    return scalarInt("SELECT coalesce((SELECT seq FROM sqlite_sequence WHERE name = 'incidents'), "
                     "(SELECT max(id) FROM incidents), 0) + 1");
  }
  std::int64_t sizeBytes() override {
    return scalarInt("SELECT page_count * page_size FROM pragma_page_count(), pragma_page_size()");
  }
  void reclaimSpace() override {
    // Free pages go back to the file system.
    detail::exec(db_, "PRAGMA incremental_vacuum", "reclaiming space");
    detail::exec(db_, "PRAGMA wal_checkpoint(TRUNCATE)", "checkpointing");
  }
  void setMaxPageCount(std::int64_t pages) override {
    detail::exec(db_, "PRAGMA max_page_count = " + std::to_string(pages), "setting the page limit");
  }

 private:
  sqlite3* db_;
  std::string path_;
  bool owned_;
};

}  // namespace

std::unique_ptr<Db> wrapSqlite(sqlite3* db, const std::string& path) {
  return std::make_unique<SqliteDb>(db, path, false);
}

std::unique_ptr<Db> openSqlite(const std::string& path, int busyTimeoutMs) {
  checkInput(!path.empty(), "no incident database file given");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) throw InputError(path + " is not a regular file");
  createOwnerOnly(path);
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_FULLMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    throw OutputError("cannot open " + path + ": " + message);
  }
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, busyTimeoutMs);
  return std::make_unique<SqliteDb>(db, path, true);
}

}  // namespace vigil::incidents::detail
