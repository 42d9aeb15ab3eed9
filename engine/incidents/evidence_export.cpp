// Export of one incident as a standalone, signed SQLite evidence file, and verification of
// evidence files and incident databases.
//
// An evidence file holds the tables incidents, evidence and audit (the incident's row, its
// blobs with their SHA-256, the audit rows about it, copied byte for byte) and a manifest
// table: 'manifest' (JSON: the SHA-256 of every record field, of every blob with its format
// and size, of every audit row, the record hash, who exported it and when, the station's
// public key), 'signature' (Ed25519 over the manifest text, hex) and 'public_key' (hex).
// A verifier recomputes everything from the rows and names each field that differs. After
// the last page follows a whole-file signature (Ed25519 over the SHA-256 of the database
// bytes), so a change in bytes no field covers (free space inside pages) is detected too.

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "canonical.h"
#include "db.h"
#include "schema.h"
#include "sqlite_db.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/incidents/sha256.h"
#include "vigil/incidents/station_key.h"

namespace vigil::incidents {

using detail::exec;
using detail::Params;
using detail::Row;
using detail::Statement;
using detail::Value;
using detail::Transaction;

namespace {

constexpr const char* kFormat = "vigil-evidence/1";

// A connection closed on scope exit.
struct Connection {
  sqlite3* db = nullptr;
  ~Connection() {
    if (db) sqlite3_close(db);
  }
};

std::string fieldsText(const std::vector<std::pair<std::string, std::string>>& row, size_t count) {
  std::string text;
  for (size_t c = 0; c < count && c < row.size(); ++c) text += row[c].first + "=" + row[c].second + "\n";
  return text;
}

// The whole-file signature after the database's last page, so that a change to any byte
// (also the free space inside pages, which no field covers) is detected. SQLite ignores
// bytes past the size its header records.
const std::string kTrailerMagic = "\nVIGIL-EVIDENCE-FILE-SIGNATURE/1\n";
const std::string kFileContext = "vigil-evidence-file/1 sha256 ";

// Size of the database proper from its header (page size × page count), 0 when unknown.
std::int64_t databaseBytes(const std::string& bytes) {
  if (bytes.size() < 100) return 0;
  const auto* h = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::int64_t pageSize = h[16] == 0 && h[17] == 1 ? 65536 : (h[16] << 8 | h[17]);
  const std::int64_t pages = (std::int64_t{h[28]} << 24) | (h[29] << 16) | (h[30] << 8) | h[31];
  return pageSize * pages;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void appendFileSignature(const std::string& path, const StationKey& key) {
  const std::string bytes = readAll(path);
  const std::int64_t size = databaseBytes(bytes);
  if (size <= 0 || static_cast<std::int64_t>(bytes.size()) != size)
    throw std::runtime_error("the evidence file's size does not match its header");
  const std::string signature = key.sign(kFileContext + sha256Hex(bytes));
  const std::string trailer =
      kTrailerMagic + toHex(reinterpret_cast<const unsigned char*>(key.publicKey().data()), key.publicKey().size()) +
      "\n" + toHex(reinterpret_cast<const unsigned char*>(signature.data()), signature.size()) + "\n";
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw OutputError("cannot sign " + path);
  const bool ok = ::write(fd, trailer.data(), trailer.size()) == static_cast<ssize_t>(trailer.size()) && ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) throw OutputError("cannot write the signature of " + path);
}

// Problems with the whole-file signature (empty when it holds). publicKeyHex: the
// manifest's key, which must be the one that signed the file.
std::vector<std::string> checkFileSignature(const std::string& path, const std::string& publicKeyHex) {
  const std::string bytes = readAll(path);
  const std::int64_t size = databaseBytes(bytes);
  if (size <= 0 || static_cast<std::int64_t>(bytes.size()) <= size)
    return {"file: the whole-file signature is missing"};
  const std::string trailer = bytes.substr(static_cast<size_t>(size));
  const size_t keyAt = kTrailerMagic.size();
  if (trailer.size() != keyAt + 64 + 1 + 128 + 1 || trailer.compare(0, keyAt, kTrailerMagic) != 0 ||
      trailer[keyAt + 64] != '\n' || trailer.back() != '\n')
    return {"file: the whole-file signature is damaged"};
  const std::string keyHex = trailer.substr(keyAt, 64);
  std::vector<std::string> problems;
  try {
    const std::string signature = fromHex(trailer.substr(keyAt + 65, 128));
    if (!StationKey::verify(fromHex(keyHex), kFileContext + sha256Hex(bytes.substr(0, static_cast<size_t>(size))),
                            signature))
      problems.push_back("file: its bytes differ from the signed evidence file (or the file signature was altered)");
  } catch (const std::exception&) {
    problems.push_back("file: the whole-file signature is damaged");
  }
  if (keyHex != publicKeyHex) problems.push_back("file: signed by another key than the manifest's station key");
  return problems;
}

}  // namespace

ExportResult IncidentStore::exportIncident(const Actor& actor, std::int64_t id, const std::string& outFile,
                                           const StationKey& key) {
  requireRole(actor, Role::Supervisor, "export evidence");
  {
    Row q;
    if (!db_->one("SELECT camera FROM incidents WHERE id = ?", {id}, q) || !maySee(actor, q.text(0)))
      throw InputError("no incident " + std::to_string(id));
  }
  // Never export evidence that no longer matches its own hashes.
  db_->query("SELECT name, data, sha256 FROM evidence WHERE incident_id = ?", {id}, [id](const Row& q) {
    if (sha256Hex(q.text(1)) != q.text(2))
      throw InputError("incident " + std::to_string(id) + ": evidence " + q.text(0) +
                       " does not match its sha256 in the database; not exported");
  });
  checkInput(!outFile.empty(), "no output file given");
  if (!detail::createOwnerOnly(outFile))
    throw InputError(outFile + " already exists; an evidence file is never overwritten");
  ExportResult result;
  result.file = outFile;
  try {
    Connection out;
    if (sqlite3_open_v2(outFile.c_str(), &out.db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK)
      throw OutputError("cannot open " + outFile + ": " + sqlite3_errmsg(out.db));
    sqlite3_busy_timeout(out.db, options_.busyTimeoutMs);
    exec(out.db, "PRAGMA journal_mode = DELETE; PRAGMA synchronous = FULL", "preparing the evidence file");
    exec(out.db, detail::kEvidenceTablesSql, "creating the evidence file's tables");
    Transaction t(out.db);
    const auto target = detail::wrapSqlite(out.db, outFile);
    // Every value is copied with its type (whichever backend it comes from): the hashes hold.
    const std::string record = detail::recordColumns(*db_) + ", record_sha256";
    auto copy = [&](const std::string& select, const std::string& table, bool blobLast6) {
      db_->query(select, {id}, [&](const Row& r) {
        Params p = r.values;
        if (blobLast6) p[5] = Value::blob(p[5].s);
        std::string marks;
        for (size_t k = 0; k < p.size(); ++k) marks += k ? ", ?" : "?";
        std::string columns;
        for (size_t k = 0; k < r.size(); ++k) columns += (k ? ", " : "") + r.name(k);
        target->run("INSERT INTO main." + table + " (" + columns + ") VALUES (" + marks + ")", p);
      });
    };
    copy("SELECT " + record + " FROM incidents WHERE id = ?", "incidents", false);
    copy("SELECT incident_id, name, format, width, height, data, sha256 FROM evidence WHERE incident_id = ?",
         "evidence", true);
    copy("SELECT seq, time, actor, action, incident_id, detail, prev_sha256, sha256 FROM audit WHERE incident_id = ? "
         "ORDER BY seq",
         "audit", false);
    const std::string outRecord = detail::recordColumns(out.db) + ", record_sha256";
    // The manifest describes what is in the file now.
    nlohmann::json manifest = {{"format", kFormat},
                               {"incident", id},
                               {"exported_utc", now()},
                               {"exported_by", actor.name()},
                               {"station_public_key", toHex(reinterpret_cast<const unsigned char*>(key.publicKey().data()), key.publicKey().size())},
                               {"pdf_report", "made by the app layer (not part of this file)"}};
    {
      Statement q(out.db, "SELECT " + outRecord + " FROM main.incidents");
      if (!q.step()) throw std::runtime_error("the incident vanished during export");
      const auto row = detail::canonicalRow(q.raw());
      nlohmann::json fields = nlohmann::json::object();
      for (size_t c = 0; c + 1 < row.size(); ++c) fields[row[c].first] = sha256Hex(row[c].second);
      manifest["fields"] = fields;
      manifest["record_sha256"] = sha256Hex(fieldsText(row, row.size() - 1));
    }
    {
      nlohmann::json evidence = nlohmann::json::object();
      Statement q(out.db, "SELECT name, format, width, height, data FROM main.evidence ORDER BY name");
      while (q.step())
        evidence[q.text(0)] = {{"format", q.text(1)}, {"width", q.integer(2)}, {"height", q.integer(3)},
                               {"sha256", sha256Hex(q.blob(4))}};
      manifest["evidence"] = evidence;
    }
    {
      nlohmann::json audit = nlohmann::json::array();
      Statement q(out.db, std::string("SELECT ") + detail::kAuditColumns + " FROM main.audit ORDER BY seq");
      while (q.step()) audit.push_back({{"seq", q.integer(0)}, {"sha256", detail::rowSha256(q.raw())}});
      manifest["audit"] = audit;
    }
    const std::string text = manifest.dump();
    const std::string signature = key.sign(text);
    {
      Statement m(out.db, "INSERT INTO main.manifest (key, value) VALUES (?, ?)");
      m.bind(1, std::string("manifest")).bind(2, text);
      m.run();
      m.reset();
      m.bind(1, std::string("signature"))
          .bind(2, toHex(reinterpret_cast<const unsigned char*>(signature.data()), signature.size()));
      m.run();
      m.reset();
      m.bind(1, std::string("public_key")).bind(2, manifest["station_public_key"].get<std::string>());
      m.run();
    }
    t.commit();
    exec(out.db, "VACUUM", "compacting the evidence file");
    sqlite3_close(out.db);
    out.db = nullptr;
    appendFileSignature(outFile, key);
    result.manifestSha256 = sha256Hex(text);
    result.stationKeyFingerprint = key.fingerprint();
  } catch (...) {
    ::unlink(outFile.c_str());
    ::unlink((outFile + "-journal").c_str());
    throw;
  }
  detail::Tx t(*db_);
  appendAudit(actor.name(), "export", id,
              "file " + outFile + "; manifest sha256 " + result.manifestSha256 + "; station key " +
                  result.stationKeyFingerprint);
  t.commit();
  return result;
}

namespace {

VerifyReport verifyEvidence(sqlite3* db) {
  VerifyReport report;
  report.kind = "evidence file";
  auto problem = [&report](const std::string& p) { report.problems.push_back(p); };
  std::map<std::string, std::string> entries;
  {
    Statement q(db, "SELECT key, value FROM manifest");
    while (q.step()) entries[q.text(0)] = q.text(1);
  }
  for (const char* k : {"manifest", "signature", "public_key"})
    if (!entries.count(k)) problem(std::string("manifest: the '") + k + "' entry is missing");
  if (!entries.count("manifest")) return report;
  const std::string& text = entries["manifest"];
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(text);
    if (!manifest.is_object() || manifest.value("format", "") != kFormat || !manifest["incident"].is_number_integer() ||
        !manifest["fields"].is_object() || !manifest["evidence"].is_object() || !manifest["audit"].is_array())
      throw std::runtime_error("structure");
  } catch (const std::exception&) {
    problem("manifest: not a valid " + std::string(kFormat) + " manifest");
    return report;
  }
  try {
    const std::string publicKey = fromHex(entries["public_key"]);
    const std::string signature = fromHex(entries["signature"]);
    report.stationKeyFingerprint = sha256Hex(publicKey);
    if (!StationKey::verify(publicKey, text, signature))
      problem("manifest: the signature does not match (manifest, signature or station key altered)");
  } catch (const std::exception&) {
    problem("manifest: the signature or the public key is not valid hex");
  }
  if (manifest.contains("exported_utc") && manifest["exported_utc"].is_string())
    report.exportedUtc = manifest["exported_utc"].get<std::string>();
  if (manifest.value("station_public_key", "") != entries["public_key"])
    problem("manifest: public_key differs from the station key named in the manifest");

  const std::int64_t id = manifest["incident"].get<std::int64_t>();
  const std::string who = "incident " + std::to_string(id);
  const std::string record = detail::recordColumns(db) + ", record_sha256";
  bool found = false;
  {
    Statement q(db, "SELECT " + record + " FROM incidents");
    while (q.step()) {
      ++report.incidents;
      const auto row = detail::canonicalRow(q.raw());
      if (q.integer(0) != id || found) {
        problem("incident " + std::to_string(q.integer(0)) + ": not the incident the manifest names (" + who + ")");
        continue;
      }
      found = true;
      const auto& fields = manifest["fields"];
      for (size_t c = 0; c + 1 < row.size(); ++c) {
        const auto f = fields.find(row[c].first);
        if (f == fields.end() || !f->is_string() || f->get<std::string>() != sha256Hex(row[c].second))
          problem(who + ": field " + row[c].first + " does not match the manifest");
      }
      const std::string hash = sha256Hex(fieldsText(row, row.size() - 1));
      if (hash != manifest.value("record_sha256", ""))
        problem(who + ": record does not match the manifest's record_sha256");
      if (q.text(sqlite3_column_count(q.raw()) - 1) != hash)
        problem(who + ": field record_sha256 does not match the record");
    }
  }
  if (!found) problem(who + ": the record is missing from the file");
  {
    std::set<std::string> seen;
    const auto& evidence = manifest["evidence"];
    Statement q(db, "SELECT incident_id, name, format, width, height, data, sha256 FROM evidence");
    while (q.step()) {
      ++report.blobs;
      const std::string name = q.text(1);
      const std::string where = who + ": evidence " + name;
      if (q.integer(0) != id) problem(where + ": field incident_id is " + std::to_string(q.integer(0)));
      const auto e = evidence.find(name);
      if (e == evidence.end() || !e->is_object()) {
        problem(where + " is not in the manifest");
        continue;
      }
      seen.insert(name);
      if (e->value("format", "") != q.text(2)) problem(where + ": field format does not match the manifest");
      if (e->value("width", -1) != q.integer(3)) problem(where + ": field width does not match the manifest");
      if (e->value("height", -1) != q.integer(4)) problem(where + ": field height does not match the manifest");
      const std::string hash = sha256Hex(q.blob(5));
      if (e->value("sha256", "") != hash) problem(where + ": field data does not match the manifest's sha256");
      if (q.text(6) != hash) problem(where + ": field sha256 does not match the data");
    }
    for (auto it = evidence.begin(); it != evidence.end(); ++it)
      if (!seen.count(it.key())) problem(who + ": evidence " + it.key() + " is missing from the file");
  }
  {
    std::map<std::int64_t, std::string> listed;
    for (const auto& a : manifest["audit"])
      if (a.is_object()) listed[a.value("seq", std::int64_t{-1})] = a.value("sha256", "");
    std::set<std::int64_t> seen;
    Statement q(db, std::string("SELECT ") + detail::kAuditColumns + ", sha256 FROM audit");
    while (q.step()) {
      ++report.auditRows;
      const std::int64_t seq = q.integer(0);
      const std::string where = who + ": audit row " + std::to_string(seq);
      const auto row = detail::canonicalRow(q.raw());
      const std::string hash = sha256Hex(fieldsText(row, row.size() - 1));
      if (q.isNull(4) || q.integer(4) != id) problem(where + ": field incident_id does not name " + who);
      const auto l = listed.find(seq);
      if (l == listed.end()) {
        problem(where + " is not in the manifest");
        continue;
      }
      seen.insert(seq);
      if (l->second != hash) problem(where + ": content does not match the manifest");
      if (q.text(7) != hash) problem(where + ": field sha256 does not match the row");
    }
    for (const auto& [seq, hash] : listed)
      if (!seen.count(seq)) problem(who + ": audit row " + std::to_string(seq) + " is missing from the file");
  }
  return report;
}

}  // namespace

VerifyReport verifyFile(const std::string& path) {
  if (detail::isPostgresUri(path)) {
    StoreOptions options;
    options.migrateUpTo = 0;  // verifying never migrates
    IncidentStore store(path, options);
    if (store.schemaVersion() == 0) throw SchemaError(store.displayName() + " holds no Vigil incident log");
    return store.verify();
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError("no such file: " + path);
  if (!S_ISREG(st.st_mode)) throw InputError(path + " is not a regular file");
  unsigned char header[100] = {0};
  {
    std::ifstream in(path, std::ios::binary);
    in.read(reinterpret_cast<char*>(header), sizeof header);
    if (in.gcount() < 100 || std::string(reinterpret_cast<char*>(header), 16) != std::string("SQLite format 3\0", 16))
      throw SchemaError(path + " is not an SQLite database (neither an evidence file nor an incident log)");
  }
  const long pageSize = header[16] == 0 && header[17] == 1 ? 65536L : (header[16] << 8 | header[17]);
  const std::int64_t pages = (std::int64_t{header[28]} << 24) | (header[29] << 16) | (header[30] << 8) | header[31];
  struct stat wal {};
  const bool hasWal = ::stat((path + "-wal").c_str(), &wal) == 0 && wal.st_size > 0;
  if (!hasWal && pages > 0 && st.st_size < pages * pageSize)
    throw SchemaError(path + " is truncated: " + std::to_string(st.st_size) + " bytes, its header says " +
                      std::to_string(pages * pageSize));
  Connection c;
  if (sqlite3_open_v2(path.c_str(), &c.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
    throw SchemaError("cannot open " + path + ": " + sqlite3_errmsg(c.db));
  sqlite3_busy_timeout(c.db, 5000);
  auto hasTable = [&c](const char* name) {
    Statement q(c.db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
    q.bind(1, std::string(name));
    return q.step();
  };
  try {
    const std::string integrity = detail::integrityCheck(c.db);
    if (integrity != "ok") throw SchemaError(path + " is damaged: " + integrity);
    if (hasTable("manifest") && hasTable("incidents") && hasTable("evidence") && hasTable("audit"))
    {
      VerifyReport report = verifyEvidence(c.db);
      std::string publicKey;
      {
        Statement q(c.db, "SELECT value FROM manifest WHERE key = 'public_key'");
        if (q.step()) publicKey = q.text(0);
      }
      for (std::string& p : checkFileSignature(path, publicKey)) report.problems.push_back(std::move(p));
      return report;
    }
    if (hasTable("schema_version")) {
      const int version = detail::schemaVersion(c.db);
      if (version > IncidentStore::kSchemaVersion)
        throw SchemaError(path + " has schema version " + std::to_string(version) + ", newer than this Vigil");
      return detail::verifyDatabase(*detail::wrapSqlite(c.db, path));
    }
  } catch (const SchemaError&) {
    throw;
  } catch (const std::exception& e) {
    // A damaged file may fail a query in a way integrity_check did not report.
    throw SchemaError(path + " cannot be read as an evidence file: " + e.what());
  }
  throw SchemaError(path + " is an SQLite database but neither a Vigil evidence file nor an incident log");
}

}  // namespace vigil::incidents
