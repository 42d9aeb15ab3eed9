// The incident store's PostgreSQL backend (libpq). One connection per store; multi-host
// URIs and target_session_attrs are libpq's own. A broken connection is re-established
// before the next transaction (the failed one reported its error and wrote nothing).

#include <libpq-fe.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "db.h"
#include "pg_schema.h"

namespace vigil::incidents::detail {

namespace {

// Type OIDs of pg_type.dat (stable across releases).
constexpr Oid kBool = 16, kBytea = 17, kInt8 = 20, kInt2 = 21, kInt4 = 23, kOid = 26, kFloat4 = 700,
              kFloat8 = 701, kNumeric = 1700;

// ?N and ? become $N (outside quotes).
std::string toDollarParams(const std::string& sql) {
  std::string out;
  out.reserve(sql.size() + 8);
  int next = 1;
  char quote = 0;
  for (size_t k = 0; k < sql.size(); ++k) {
    const char c = sql[k];
    if (quote) {
      out += c;
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '\'' || c == '"') {
      quote = c;
      out += c;
      continue;
    }
    if (c != '?') {
      out += c;
      continue;
    }
    size_t e = k + 1;
    while (e < sql.size() && sql[e] >= '0' && sql[e] <= '9') ++e;
    if (e > k + 1) {
      const int n = std::atoi(sql.substr(k + 1, e - k - 1).c_str());
      out += "$" + std::to_string(n);
      next = std::max(next, n + 1);
      k = e - 1;
    } else {
      out += "$" + std::to_string(next++);
    }
  }
  return out;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  throw std::runtime_error("bad hex in a bytea value");
}

std::string decodeBytea(const char* p, int n) {
  if (n < 2 || p[0] != '\\' || p[1] != 'x') throw std::runtime_error("bytea value not in hex format");
  std::string out;
  out.reserve(static_cast<size_t>(n - 2) / 2);
  for (int k = 2; k + 1 < n; k += 2) out += static_cast<char>(hexDigit(p[k]) << 4 | hexDigit(p[k + 1]));
  return out;
}

std::string firstLines(const char* message) {
  std::string m = message ? message : "";
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  std::string out;
  for (char c : m) {
    if (c == '\n' || c == '\t') c = ' ';
    if (c == ' ' && !out.empty() && out.back() == ' ') continue;
    out += c;
  }
  m = out;
  return m;
}

// A statement's column names, read once and shared by its rows.
std::shared_ptr<std::vector<std::string>> columnNames(const PGresult* res) {
  auto names = std::make_shared<std::vector<std::string>>();
  for (int c = 0; c < PQnfields(res); ++c) names->push_back(PQfname(res, c));
  return names;
}

// The first error of a batch: its primary message (the whole message when it has none) and
// its SQLSTATE. A later error keeps neither.
void keepFirstError(const PGresult* res, std::string& error, std::string& state) {
  if (!error.empty()) return;
  error = firstLines(PQresultErrorField(res, PG_DIAG_MESSAGE_PRIMARY));
  if (error.empty()) error = firstLines(PQresultErrorMessage(res));
  const char* s = PQresultErrorField(res, PG_DIAG_SQLSTATE);
  state = s ? s : "";
}

class PgDb final : public Db {
 public:
  PgDb(PGconn* conn, std::string uri, int busyTimeoutMs, int statementTimeoutMs)
      : conn_(conn), uri_(std::move(uri)), busyTimeoutMs_(busyTimeoutMs),
        statementTimeoutMs_(statementTimeoutMs > 0 ? statementTimeoutMs : std::max(30000, 6 * busyTimeoutMs)) {
    PQsetNoticeProcessor(conn_, [](void*, const char*) {}, nullptr);
    configureSession();
  }
  ~PgDb() override { PQfinish(conn_); }
  bool postgres() const override { return true; }
  std::string where() const override { return redactUri(uri_); }

  std::int64_t query(const std::string& sql, const Params& params, const RowHandler& onRow) override {
    if (!inTransaction_) reconnectIfBroken();
    startIfPending();
    const std::string text = toDollarParams(sql);
    const Bound b(params);
    if (!PQsendQueryParams(conn_, text.c_str(), static_cast<int>(params.size()), b.types.data(), b.values.data(),
                           b.lengths.data(), b.formats.data(), 0))
      throwConnection("sending a query");
    PQsetSingleRowMode(conn_);
    std::int64_t changed = 0;
    std::shared_ptr<std::vector<std::string>> names;
    std::string error, state;
    bool handlerFailed = false;
    std::exception_ptr handlerError;
    while (PGresult* res = PQgetResult(conn_)) {
      const ExecStatusType st = PQresultStatus(res);
      if (st == PGRES_SINGLE_TUPLE && onRow && !handlerFailed) {
        if (!names) names = columnNames(res);
        try {
          onRow(readRow(res, names, 0));
        } catch (...) {
          handlerFailed = true;
          handlerError = std::current_exception();
        }
      } else if (st == PGRES_COMMAND_OK || st == PGRES_TUPLES_OK) {
        const char* n = PQcmdTuples(res);
        if (n && *n) changed = std::atoll(n);
      } else if (st == PGRES_FATAL_ERROR) {
        keepFirstError(res, error, state);
      }
      PQclear(res);
    }
    // A connection lost mid-statement reports an error without SQLSTATE: unreachable first.
    if (PQstatus(conn_) == CONNECTION_BAD) throwConnection("reading an answer");
    if (!error.empty()) throwTyped(state, error);
    if (handlerFailed) std::rethrow_exception(handlerError);
    return changed;
  }

  void exec(const std::string& sql) override {
    if (!inTransaction_) reconnectIfBroken();
    startIfPending();
    PGresult* res = PQexec(conn_, sql.c_str());
    const ExecStatusType st = res ? PQresultStatus(res) : PGRES_FATAL_ERROR;
    if (st == PGRES_COMMAND_OK || st == PGRES_TUPLES_OK) {
      PQclear(res);
      return;
    }
    if (!res || PQstatus(conn_) == CONNECTION_BAD) {
      PQclear(res);
      throwConnection("running a statement");
    }
    const char* s = PQresultErrorField(res, PG_DIAG_SQLSTATE);
    const std::string state = s ? s : "", message = firstLines(PQresultErrorField(res, PG_DIAG_MESSAGE_PRIMARY));
    PQclear(res);
    throwTyped(state, message);
  }

  // BEGIN goes with the transaction's first statement (one round trip fewer).
  void begin() override {
    reconnectIfBroken();
    inTransaction_ = true;
    beginPending_ = true;
  }
  void commit() override {
    inTransaction_ = false;
    if (beginPending_) {
      beginPending_ = false;  // nothing was sent: nothing to commit
      return;
    }
    exec("COMMIT");
  }
  void rollback() noexcept override {
    inTransaction_ = false;
    if (beginPending_) {
      beginPending_ = false;
      return;
    }
    if (PQstatus(conn_) != CONNECTION_OK) return;
    if (PQpipelineStatus(conn_) != PQ_PIPELINE_OFF) PQexitPipelineMode(conn_);
    PQclear(PQexec(conn_, "ROLLBACK"));
  }
  void lockAuditChain() override { run("SELECT pg_advisory_xact_lock(?)", {kAuditLockKey}); }
  std::optional<Batched> auditChainLock() const override {
    return Batched{"SELECT pg_advisory_xact_lock(?)", {kAuditLockKey}};
  }
  std::vector<std::vector<Row>> batch(const std::vector<Batched>& statements) override {
    return pipeline(statements, false);
  }
  void commitAfter(const std::vector<Batched>& statements) override { pipeline(statements, true); }

  void openSchema(int targetVersion, const std::string& now) override {
    analysis_.reset();
    openPgSchema(*this, targetVersion, now);
  }
  int schemaVersion() override { return pgSchemaVersion(*this); }
  bool hasAnalysisColumn() override {
    // Asked on every insert: the catalogue once per opening (migrations only add columns).
    if (!analysis_)
      analysis_ = scalarInt("SELECT count(*) FROM pg_catalog.pg_attribute WHERE attrelid = 'incidents'::regclass "
                            "AND attname = 'analysis' AND NOT attisdropped") > 0;
    return *analysis_;
  }
  std::string integrityCheck() override { return "ok"; }  // the server checks its pages itself
  std::int64_t nextIncidentId() override {
    // In a batch: with the transaction's BEGIN when it is the first statement.
    const std::vector<std::vector<Row>> answer = batch({{"SELECT nextval('incidents_id_seq')", {}}});
    if (answer.front().empty()) throw std::runtime_error("no answer to nextval('incidents_id_seq')");
    return answer.front().front().integer(0);
  }
  std::int64_t sizeBytes() override {
    return scalarInt("SELECT (pg_total_relation_size('incidents') + pg_total_relation_size('evidence') + "
                     "pg_total_relation_size('audit'))::bigint");
  }
  void reclaimSpace() override {
    // Freed space is reused by the server; VACUUM (the owner only) makes it reusable now and
    // gives trailing pages back. Another role is skipped with a notice, not an error.
    exec("VACUUM incidents, evidence");
  }
  void setMaxPageCount(std::int64_t) override {
    throw InputError("a page quota is SQLite's; on PostgreSQL the server's disk is the limit");
  }

  void setStatementTimeout(int ms) override {
    statementTimeoutMs_ = ms;
    exec("SET statement_timeout = " + std::to_string(ms));
  }

  int changeSocket() override {
    if (!listening_) {
      exec("LISTEN vigil_incidents");
      listening_ = true;
    }
    return PQsocket(conn_);
  }
  std::vector<std::int64_t> takeChanges() override {
    std::vector<std::int64_t> ids;
    if (!listening_) return ids;
    if (!PQconsumeInput(conn_) || PQstatus(conn_) != CONNECTION_OK) {
      // Lost: listen again on a new connection (what was sent meanwhile is gone: reload).
      reconnectIfBroken();
      throw StoreUnreachableError("the live-review connection to " + where() + " was lost and is back");
    }
    while (PGnotify* n = PQnotifies(conn_)) {
      ids.push_back(std::atoll(n->extra));
      PQfreemem(n);
    }
    return ids;
  }

 private:
  void configureSession() {
    // Lock waits end like SQLite's busy timeout; a statement never hangs a workstation.
    exec("SET lock_timeout = " + std::to_string(busyTimeoutMs_) + "; SET statement_timeout = " +
         std::to_string(statementTimeoutMs_) + "; SET client_min_messages = warning");
    if (listening_) exec("LISTEN vigil_incidents");
  }

  void reconnectIfBroken() {
    if (PQstatus(conn_) == CONNECTION_OK && !mustReset_) return;
    mustReset_ = false;
    beginPending_ = false;
    PQreset(conn_);
    if (PQstatus(conn_) != CONNECTION_OK) throwConnection("reconnecting");
    configureSession();
  }

  // The parameters as libpq takes them: text for numbers, binary for text and bytea.
  struct Bound {
    explicit Bound(const Params& params)
        : numbers(params.size()), values(params.size()), lengths(params.size()), formats(params.size()),
          types(params.size()) {
      for (size_t k = 0; k < params.size(); ++k) {
        const Value& v = params[k];
        switch (v.kind) {
          case Value::Kind::Null: values[k] = nullptr; break;
          case Value::Kind::Int:
            numbers[k] = std::to_string(v.i);
            values[k] = numbers[k].c_str();
            types[k] = kInt8;
            break;
          case Value::Kind::Real: {
            char buffer[40];
            std::snprintf(buffer, sizeof buffer, "%.17g", v.r);
            numbers[k] = buffer;
            values[k] = numbers[k].c_str();
            types[k] = kFloat8;
            break;
          }
          case Value::Kind::Text:
          case Value::Kind::Blob:
            // Binary format: the bytes as they are, for bytea and text alike.
            values[k] = v.s.data();
            lengths[k] = static_cast<int>(v.s.size());
            formats[k] = 1;
            break;
        }
      }
    }
    std::vector<std::string> numbers;
    std::vector<const char*> values;
    std::vector<int> lengths, formats;
    std::vector<Oid> types;
  };

  // A BEGIN not sent yet goes now, on its own (a statement that is not batched).
  void startIfPending() {
    if (!beginPending_) return;
    beginPending_ = false;
    PGresult* res = PQexec(conn_, "BEGIN");
    const bool ok = res && PQresultStatus(res) == PGRES_COMMAND_OK;
    PQclear(res);
    if (!ok) throwConnection("starting a transaction");
  }

  // The statements (after a pending BEGIN, before COMMIT when `commit`) in one round trip:
  // libpq's pipeline mode, one sync at the end. The server runs them in order; after a
  // failure it skips the rest up to the sync (the transaction is then aborted, for the
  // caller's rollback).
  std::vector<std::vector<Row>> pipeline(const std::vector<Batched>& statements, bool commit) {
    if (!inTransaction_) reconnectIfBroken();
    if (!PQenterPipelineMode(conn_)) throwConnection("starting a pipeline");
    std::vector<std::string> texts;
    texts.reserve(statements.size() + 2);
    const bool withBegin = beginPending_;
    beginPending_ = false;
    if (withBegin) texts.push_back("BEGIN");
    for (const Batched& st : statements) texts.push_back(toDollarParams(st.sql));
    if (commit) texts.push_back("COMMIT");
    const size_t first = withBegin ? 1 : 0;
    for (size_t k = 0; k < texts.size(); ++k) {
      const bool own = k >= first && k - first < statements.size();
      const Params none;
      const Params& params = own ? statements[k - first].params : none;
      const Bound b(params);
      if (!PQsendQueryParams(conn_, texts[k].c_str(), static_cast<int>(params.size()), b.types.data(),
                             b.values.data(), b.lengths.data(), b.formats.data(), 0))
        throwPipeline("sending a query");
    }
    if (!PQpipelineSync(conn_)) throwPipeline("sending a query");
    if (commit) inTransaction_ = false;  // ended by the COMMIT, or rolled back by the caller
    std::vector<std::vector<Row>> out(statements.size());
    std::string error, state;
    for (size_t k = 0; k < texts.size(); ++k) {
      const bool own = k >= first && k - first < statements.size();
      std::shared_ptr<std::vector<std::string>> names;
      while (PGresult* res = PQgetResult(conn_)) {
        const ExecStatusType st = PQresultStatus(res);
        // Rows at once, or one by one: libpq can still be in the single-row mode that query()
        // asks for (seen after a forward's queries).
        if ((st == PGRES_TUPLES_OK || st == PGRES_SINGLE_TUPLE) && own) {
          if (!names) names = columnNames(res);
          for (int r = 0; r < PQntuples(res); ++r) out[k - first].push_back(readRow(res, names, r));
        } else if (st == PGRES_FATAL_ERROR) {
          keepFirstError(res, error, state);
        }
        PQclear(res);
      }
      if (PQstatus(conn_) == CONNECTION_BAD) throwPipeline("reading an answer");
    }
    PGresult* sync = PQgetResult(conn_);
    const bool synced = sync && PQresultStatus(sync) == PGRES_PIPELINE_SYNC;
    PQclear(sync);
    if (!synced || !PQexitPipelineMode(conn_)) throwPipeline("reading an answer");
    if (!error.empty()) throwTyped(state, error);
    return out;
  }

  [[noreturn]] void throwPipeline(const std::string& what) {
    // A connection that failed mid-pipeline is not used again as it is.
    mustReset_ = true;
    throwConnection(what);
  }

  Row readRow(PGresult* res, const std::shared_ptr<std::vector<std::string>>& names, int r) {
    Row row;
    row.names = names;
    const int n = PQnfields(res);
    row.values.resize(static_cast<size_t>(n));
    for (int c = 0; c < n; ++c) {
      if (PQgetisnull(res, r, c)) continue;
      const char* p = PQgetvalue(res, r, c);
      const int len = PQgetlength(res, r, c);
      Value& v = row.values[static_cast<size_t>(c)];
      switch (PQftype(res, c)) {
        case kInt2: case kInt4: case kInt8: case kOid: v = Value(static_cast<std::int64_t>(std::atoll(p))); break;
        case kBool: v = Value(static_cast<std::int64_t>(p[0] == 't')); break;
        case kFloat4: case kFloat8: case kNumeric: v = Value(std::strtod(p, nullptr)); break;
        case kBytea: v = Value(decodeBytea(p, len)); break;
        default: v = Value(std::string(p, static_cast<size_t>(len))); break;
      }
    }
    return row;
  }

  [[noreturn]] void throwConnection(const std::string& what) {
    inTransaction_ = false;
    throw StoreUnreachableError("the incident database server " + where() + " cannot be reached (" + what +
                                ": " + firstLines(PQerrorMessage(conn_)) + "); nothing was written");
  }

  [[noreturn]] void throwTyped(const std::string& state, const std::string& message) {
    const std::string cls = state.substr(0, 2);
    if (cls == "53")
      throw StoreFullError("the incident database server's disk is full (" + message +
                           "); nothing of this operation was written, free space on the server and retry");
    if (state == "55P03" || state == "40P01" || state == "40001")
      throw StoreBusyError("the incident database is locked by another connection (" + message +
                           "); nothing was written, retry when it is released");
    if (state == "57014")
      throw StoreBusyError("the incident database server did not answer in time (" + message +
                           "); nothing was written, retry");
    if (state == "42501")
      throw PermissionError("the database server refused it: " + message +
                            " (this connection's database role lacks the right; use the supervisor's or admin's)");
    if (cls == "08" || cls == "57")
      throw StoreUnreachableError("the incident database server " + where() + " went away (" + message +
                                  "); nothing was written");
    if (cls == "23" || cls == "22" || state == "P0001") throw InputError("the incident database refused it: " + message);
    throw std::runtime_error("incident database " + where() + ": " + message + " (SQLSTATE " + state + ")");
  }

  PGconn* conn_;
  std::string uri_;
  int busyTimeoutMs_;
  int statementTimeoutMs_;
  bool inTransaction_ = false;
  bool beginPending_ = false;
  bool mustReset_ = false;
  bool listening_ = false;
  std::optional<bool> analysis_;
};

}  // namespace

std::unique_ptr<Db> openPostgres(const std::string& uri, int busyTimeoutMs, int statementTimeoutMs) {
  char* parseError = nullptr;
  PQconninfoOption* parsed = PQconninfoParse(uri.c_str(), &parseError);
  if (!parsed) {
    const std::string why = parseError ? firstLines(parseError) : "out of memory";
    PQfreemem(parseError);
    throw InputError("not a valid PostgreSQL connection URI " + redactUri(uri) + ": " + why);
  }
  PQconninfoFree(parsed);
  // Defaults first: what the URI says wins (expand_dbname).
  const char* keys[] = {"connect_timeout", "application_name", "dbname", nullptr};
  const char* values[] = {"5", "vigil", uri.c_str(), nullptr};
  PGconn* conn = PQconnectdbParams(keys, values, 1);
  if (!conn) throw std::runtime_error("out of memory connecting to the incident database");
  if (PQstatus(conn) != CONNECTION_OK) {
    const std::string message = firstLines(PQerrorMessage(conn));
    PQfinish(conn);
    const std::string where = redactUri(uri);
    if (message.find("password authentication failed") != std::string::npos ||
        message.find("no password supplied") != std::string::npos ||
        message.find("authentication failed") != std::string::npos)
      throw AuthError("the database server " + where + " refused the login: " + message);
    if (message.find("does not exist") != std::string::npos)
      throw InputError("the database server " + where + " has no such database or role: " + message);
    throw StoreUnreachableError("the incident database server " + where + " cannot be reached: " + message);
  }
  return std::make_unique<PgDb>(conn, uri, busyTimeoutMs, statementTimeoutMs);
}

}  // namespace vigil::incidents::detail
