#pragma once
// Private: thin RAII over the SQLite C API for the incident store and its evidence files.
// Every SQLite failure becomes a typed exception (store_errors.h) with a message a person
// can act on.

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>

#include "vigil/incidents/store_errors.h"

namespace vigil::incidents::detail {

// Throws the typed error matching SQLite result code rc (FULL, BUSY/LOCKED, NOTADB/CORRUPT,
// anything else: std::runtime_error). `what` names the operation.
[[noreturn]] void throwSqlite(sqlite3* db, int rc, const std::string& what);

void exec(sqlite3* db, const std::string& sql, const std::string& what);

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, const std::string& text);
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bindBlob(int index, const std::string& bytes);
  Statement& bindNull(int index);
  Statement& bind(int index, const std::optional<std::int64_t>& value);

  // True while there is a row; throws on error.
  bool step();
  // step() that expects completion (INSERT/UPDATE/DELETE).
  void run();
  void reset();
  sqlite3_stmt* raw() const { return stmt_; }

  std::string text(int column) const;
  std::string blob(int column) const;
  std::int64_t integer(int column) const;
  double real(int column) const;
  bool isNull(int column) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
};

// BEGIN IMMEDIATE ... COMMIT; rolled back by the destructor unless committed.
class Transaction {
 public:
  explicit Transaction(sqlite3* db);
  ~Transaction();
  void commit();

 private:
  sqlite3* db_;
  bool done_ = false;
};

// Creates path with mode 0600 if it does not exist (open(2) O_CREAT|O_EXCL). Returns true
// when it created the file. Throws OutputError when it cannot.
bool createOwnerOnly(const std::string& path);

}  // namespace vigil::incidents::detail

#include <memory>
namespace vigil::incidents::detail {
class Db;
// The store's database interface over a connection the caller keeps and closes.
std::unique_ptr<Db> wrapSqlite(sqlite3* db, const std::string& path);
}  // namespace vigil::incidents::detail
