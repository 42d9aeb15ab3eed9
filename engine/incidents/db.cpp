#include "db.h"

#include <stdexcept>

namespace vigil::incidents::detail {

std::int64_t Row::integer(size_t c) const {
  const Value& v = values.at(c);
  if (v.kind == Value::Kind::Int) return v.i;
  if (v.kind == Value::Kind::Real) return static_cast<std::int64_t>(v.r);
  if (v.kind == Value::Kind::Null) return 0;
  throw std::runtime_error("column " + name(c) + " is not a number");
}

double Row::real(size_t c) const {
  const Value& v = values.at(c);
  if (v.kind == Value::Kind::Real) return v.r;
  if (v.kind == Value::Kind::Int) return static_cast<double>(v.i);
  if (v.kind == Value::Kind::Null) return 0.0;
  throw std::runtime_error("column " + name(c) + " is not a number");
}

const std::string& Row::text(size_t c) const {
  static const std::string kEmpty;
  const Value& v = values.at(c);
  return v.kind == Value::Kind::Text || v.kind == Value::Kind::Blob ? v.s : kEmpty;
}

std::int64_t Db::run(const std::string& sql, const Params& params) { return query(sql, params, nullptr); }

std::vector<Row> Db::all(const std::string& sql, const Params& params) {
  std::vector<Row> rows;
  query(sql, params, [&rows](const Row& r) { rows.push_back(r); });
  return rows;
}

bool Db::one(const std::string& sql, const Params& params, Row& row) {
  bool found = false;
  query(sql, params, [&](const Row& r) {
    if (!found) row = r;
    found = true;
  });
  return found;
}

std::int64_t Db::scalarInt(const std::string& sql, const Params& params) {
  Row r;
  if (!one(sql, params, r)) throw std::runtime_error("no answer to " + sql);
  return r.integer(0);
}

std::vector<std::vector<Row>> Db::batch(const std::vector<Batched>& statements) {
  std::vector<std::vector<Row>> out;
  out.reserve(statements.size());
  for (const Batched& s : statements) out.push_back(all(s.sql, s.params));
  return out;
}

void Db::commitAfter(const std::vector<Batched>& statements) {
  for (const Batched& s : statements) run(s.sql, s.params);
  commit();
}

bool isPostgresUri(const std::string& location) {
  return location.rfind("postgresql://", 0) == 0 || location.rfind("postgres://", 0) == 0;
}

std::string redactUri(const std::string& uri) {
  // postgresql://user:password@host/... -> postgresql://user:***@host/...; password=... too.
  std::string out = uri;
  const size_t scheme = out.find("://");
  if (scheme != std::string::npos) {
    const size_t at = out.find('@', scheme + 3);
    const size_t slash = out.find('/', scheme + 3);
    if (at != std::string::npos && (slash == std::string::npos || at < slash)) {
      const size_t colon = out.find(':', scheme + 3);
      if (colon != std::string::npos && colon < at) out.replace(colon + 1, at - colon - 1, "***");
    }
  }
  const size_t p = out.find("password=");
  if (p != std::string::npos) {
    const size_t end = out.find('&', p);
    out.replace(p + 9, (end == std::string::npos ? out.size() : end) - p - 9, "***");
  }
  return out;
}

}  // namespace vigil::incidents::detail
