#include "vigil/incidents/incident_store.h"

#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <future>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "canonical.h"
#include "schema.h"
#include "sodium_init.h"
#include "sqlite_db.h"
#include "utc_time.h"
#include "vigil/incidents/sha256.h"

namespace vigil::incidents {

using detail::exec;
using detail::Statement;
using detail::Transaction;

namespace {

const std::string kZeroHash(64, '0');

int rank(Role role) { return static_cast<int>(role); }

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

// Fast lossless PNG: giving OpenCV no IMWRITE_PNG_COMPRESSION keeps its speed path (the SUB
// filter on every row, zlib level 1) and RLE matching. An explicit level makes libpng try
// all five filters per row: measured on 1280x960 station frames, 2 to 3 times slower for a
// file only 5 % smaller (frames) or 50 % larger (float maps, with Huffman-only).
const std::vector<int> kFastPng = {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_RLE};

// Encodes one evidence image losslessly: 8/16-bit as PNG, single-channel float as png-f32,
// other float as TIFF.
EvidenceBlob encodeImage(const EvidenceImage& image) {
  checkInput(!image.name.empty() && image.name.size() <= 64, "an evidence image needs a name of 1 to 64 characters");
  for (unsigned char c : image.name)
    checkInput(std::isalnum(c) || c == '_' || c == '-' || c == '.',
               "evidence image name \"" + image.name + "\" may only use letters, digits, '_', '-', '.'");
  checkInput(!image.image.empty(), "evidence image \"" + image.name + "\" is empty");
  EvidenceBlob blob;
  blob.name = image.name;
  blob.width = image.image.cols;
  blob.height = image.image.rows;
  std::vector<uchar> bytes;
  const int depth = image.image.depth();
  bool ok = false;
  if (depth == CV_8U || depth == CV_16U) {
    blob.format = "png";
    ok = cv::imencode(".png", image.image, bytes, kFastPng);
  } else if (depth == CV_32F && image.image.channels() == 1) {
    // The float32 bits, little-endian, as the four 8-bit channels of a PNG: exact, and a
    // third of the size of a raw TIFF (the I/O dominates an insert with full-size maps).
    blob.format = "png-f32";
    const cv::Mat continuous = image.image.isContinuous() ? image.image : image.image.clone();
    const cv::Mat bytesView(continuous.rows, continuous.cols, CV_8UC4, const_cast<uchar*>(continuous.data));
    ok = cv::imencode(".png", bytesView, bytes, kFastPng);
  } else if (depth == CV_32F) {
    blob.format = "tiff";
    ok = cv::imencode(".tiff", image.image, bytes);
  } else {
    throw InputError("evidence image \"" + image.name +
                     "\" must be 8-bit, 16-bit or float32, not OpenCV depth " + std::to_string(depth));
  }
  if (!ok) throw InputError("evidence image \"" + image.name + "\" could not be encoded");
  blob.data.assign(bytes.begin(), bytes.end());
  blob.sha256 = sha256Hex(blob.data);
  return blob;
}

// The password policy: 8 to 4096 characters, and not the user's own name (in any case).
std::string hashPassword(const std::string& name, const std::string& password) {
  checkInput(password.size() >= 8, "a password needs at least 8 characters");
  const auto lower = [](std::string t) {
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t;
  };
  checkInput(lower(password) != lower(name), "a password may not be the user's name");
  checkInput(password.size() <= 4096, "a password may have at most 4096 characters");
  char out[crypto_pwhash_STRBYTES];
  if (crypto_pwhash_str(out, password.data(), password.size(), crypto_pwhash_OPSLIMIT_INTERACTIVE,
                        crypto_pwhash_MEMLIMIT_INTERACTIVE) != 0)
    throw std::runtime_error("out of memory while hashing a password");
  return out;
}

void checkName(const std::string& name) {
  checkInput(!name.empty() && name.size() <= 64, "a user name needs 1 to 64 characters");
  for (unsigned char c : name)
    checkInput(c > 0x20 && c != 0x7f, "a user name may not contain spaces or control characters");
}

}  // namespace

IncidentStore::IncidentStore(const std::string& path, StoreOptions options)
    : path_(path), options_(std::move(options)) {
  detail::initSodium();
  checkInput(!path.empty(), "no incident database file given");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw InputError(path + " is not a regular file");
  const bool created = detail::createOwnerOnly(path);
  const int rc = sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_FULLMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw OutputError("cannot open " + path + ": " + message);
  }
  try {
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, options_.busyTimeoutMs);
    detail::openSchema(db_, path, created, options_.migrateUpTo < 0 ? kSchemaVersion : options_.migrateUpTo,
                       now());
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

IncidentStore::~IncidentStore() {
  if (db_) sqlite3_close(db_);
}

int IncidentStore::schemaVersion() const { return detail::schemaVersion(db_); }

std::string IncidentStore::now() const { return options_.clock ? options_.clock() : detail::utcNow(); }

std::string IncidentStore::workstationName() const {
  if (!options_.workstation.empty()) return options_.workstation;
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0 || host[0] == 0) return "unknown";
  return host;
}

void IncidentStore::setMaxPageCount(std::int64_t pages) {
  exec(db_, "PRAGMA max_page_count = " + std::to_string(pages), "setting the page limit");
}

// ---------------------------------------------------------------- actors and roles

void IncidentStore::requireActor(const Actor& actor) const {
  if (actor.store_ != this) throw PermissionError("this user was not logged in on " + path_);
  Statement q(db_, "SELECT locked FROM users WHERE name = ?");
  q.bind(1, actor.name());
  if (!q.step()) throw PermissionError("user \"" + actor.name() + "\" no longer exists");
  if (q.integer(0)) throw PermissionError("user \"" + actor.name() + "\" is locked");
}

void IncidentStore::requireRole(const Actor& actor, Role minimum, const char* what) const {
  requireActor(actor);
  // The role as stored now: a demoted user loses the right at once.
  Statement q(db_, "SELECT role FROM users WHERE name = ?");
  q.bind(1, actor.name());
  q.step();
  const Role current = roleFromString(q.text(0));
  if (rank(current) < rank(minimum))
    throw PermissionError(std::string("user \"") + actor.name() + "\" (" + toString(current) +
                          ") may not " + what + "; that needs the " + toString(minimum) + " role");
}

bool IncidentStore::maySee(const Actor& actor, const std::string& camera) const {
  if (actor.cameras().empty()) return true;
  const auto allowed = splitList(actor.cameras());
  return std::find(allowed.begin(), allowed.end(), camera) != allowed.end();
}

void IncidentStore::appendAudit(const std::string& actor, const std::string& action,
                                std::optional<std::int64_t> incidentId, const std::string& detail) {
  std::int64_t seq = 1;
  std::string prev = kZeroHash;
  {
    Statement last(db_, "SELECT seq, sha256 FROM audit ORDER BY seq DESC LIMIT 1");
    if (last.step()) {
      seq = last.integer(0) + 1;
      prev = last.text(1);
    }
  }
  const std::string time = now();
  // The hash covers exactly what a later "SELECT <audit columns> FROM audit" returns.
  Statement canon(db_,
                  "SELECT ?1 AS seq, ?2 AS time, ?3 AS actor, ?4 AS action, ?5 AS incident_id, "
                  "?6 AS detail, ?7 AS prev_sha256");
  canon.bind(1, seq).bind(2, time).bind(3, actor).bind(4, action).bind(5, incidentId).bind(6, detail).bind(7, prev);
  canon.step();
  const std::string hash = detail::rowSha256(canon.raw());
  Statement insert(db_,
                   "INSERT INTO audit (seq, time, actor, action, incident_id, detail, prev_sha256, sha256) "
                   "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  insert.bind(1, seq).bind(2, time).bind(3, actor).bind(4, action).bind(5, incidentId).bind(6, detail).bind(7, prev).bind(8, hash);
  insert.run();
}

void IncidentStore::rehashRecord(std::int64_t id) {
  std::string hash;
  {
    Statement q(db_, "SELECT " + detail::recordColumns(db_) + " FROM incidents WHERE id = ?");
    q.bind(1, id);
    if (!q.step()) throw InputError("no incident " + std::to_string(id));
    hash = detail::rowSha256(q.raw());
  }
  Statement u(db_, "UPDATE incidents SET record_sha256 = ? WHERE id = ?");
  u.bind(1, hash).bind(2, id);
  u.run();
}

// ---------------------------------------------------------------- users

bool IncidentStore::hasUsers() const {
  Statement q(db_, "SELECT EXISTS (SELECT 1 FROM users)");
  q.step();
  return q.integer(0) != 0;
}

Actor IncidentStore::bootstrapUser(const std::string& name, Role role, const std::string& password) {
  checkName(name);
  const std::string hash = hashPassword(name, password);
  Transaction t(db_);
  if (hasUsers()) throw PermissionError("the database already has users; log in as an admin to add one");
  Statement insert(db_, "INSERT INTO users (name, role, password_hash, created) VALUES (?, ?, ?, ?)");
  insert.bind(1, name).bind(2, std::string(toString(role))).bind(3, hash).bind(4, now());
  insert.run();
  appendAudit(name, "user add", std::nullopt,
              "first user \"" + name + "\" (" + toString(role) + "), created without a login");
  t.commit();
  return Actor(this, name, role, "");
}

Actor IncidentStore::login(const std::string& name, const std::string& password) {
  std::optional<Role> role;
  std::string hash, cameras;
  bool locked = false;
  {
    Statement q(db_, "SELECT role, password_hash, locked, cameras FROM users WHERE name = ?");
    q.bind(1, name);
    if (q.step()) {
      role = roleFromString(q.text(0));
      hash = q.text(1);
      locked = q.integer(2) != 0;
      cameras = q.text(3);
    }
  }
  // The slow Argon2id check runs outside the write transaction.
  const bool good = role && !locked &&
                    crypto_pwhash_str_verify(hash.c_str(), password.data(), password.size()) == 0;
  // Every login and failed login names the workstation it came from.
  const std::string at = " at workstation " + workstationName();
  Transaction t(db_);
  if (!role) {
    appendAudit(name, "failed login", std::nullopt, "unknown user" + at);
    t.commit();
    throw AuthError("unknown user \"" + name + "\"");
  }
  if (locked) {
    appendAudit(name, "failed login", std::nullopt, "account locked" + at);
    t.commit();
    throw AuthError("user \"" + name + "\" is locked after " + std::to_string(kMaxFailedLogins) +
                    " failed logins; an admin must set a new password (incidents users passwd)");
  }
  if (!good) {
    Statement u(db_,
                "UPDATE users SET failed_attempts = failed_attempts + 1, "
                "locked = (failed_attempts + 1 >= ?) WHERE name = ? RETURNING failed_attempts, locked");
    u.bind(1, static_cast<std::int64_t>(kMaxFailedLogins)).bind(2, name);
    u.step();
    const std::int64_t failed = u.integer(0);
    const bool nowLocked = u.integer(1) != 0;
    u.run();
    appendAudit(name, "failed login", std::nullopt,
                "wrong password (" + std::to_string(failed) + " in a row)" + (nowLocked ? "; account locked" : "") + at);
    t.commit();
    throw AuthError(nowLocked ? "wrong password for \"" + name + "\"; the account is now locked"
                              : "wrong password for \"" + name + "\"");
  }
  Statement u(db_, "UPDATE users SET failed_attempts = 0 WHERE name = ?");
  u.bind(1, name);
  u.run();
  appendAudit(name, "login", std::nullopt, std::string("role ") + toString(*role) + at);
  t.commit();
  return Actor(this, name, *role, cameras);
}

void IncidentStore::addUser(const Actor& actor, const std::string& name, Role role,
                            const std::string& password, const std::string& cameras) {
  requireRole(actor, Role::Admin, "add users");
  checkName(name);
  const std::string hash = hashPassword(name, password);
  Transaction t(db_);
  Statement exists(db_, "SELECT 1 FROM users WHERE name = ?");
  exists.bind(1, name);
  if (exists.step()) throw InputError("user \"" + name + "\" already exists");
  Statement insert(db_, "INSERT INTO users (name, role, password_hash, created, cameras) VALUES (?, ?, ?, ?, ?)");
  insert.bind(1, name).bind(2, std::string(toString(role))).bind(3, hash).bind(4, now()).bind(5, cameras);
  insert.run();
  appendAudit(actor.name(), "user add", std::nullopt,
              "user \"" + name + "\" (" + toString(role) + ")" + (cameras.empty() ? "" : " cameras " + cameras));
  t.commit();
}

void IncidentStore::setRole(const Actor& actor, const std::string& name, Role role) {
  requireRole(actor, Role::Admin, "change roles");
  Transaction t(db_);
  Statement q(db_, "SELECT role FROM users WHERE name = ?");
  q.bind(1, name);
  if (!q.step()) throw InputError("unknown user \"" + name + "\"");
  const std::string before = q.text(0);
  Statement u(db_, "UPDATE users SET role = ? WHERE name = ?");
  u.bind(1, std::string(toString(role))).bind(2, name);
  u.run();
  appendAudit(actor.name(), "role change", std::nullopt,
              "user \"" + name + "\": " + before + " -> " + toString(role));
  t.commit();
}

void IncidentStore::setPassword(const Actor& actor, const std::string& name, const std::string& password) {
  if (name != actor.name())
    requireRole(actor, Role::Admin, "set another user's password");
  else
    requireActor(actor);
  const std::string hash = hashPassword(name, password);
  Transaction t(db_);
  Statement u(db_, "UPDATE users SET password_hash = ?, failed_attempts = 0, locked = 0 WHERE name = ?");
  u.bind(1, hash).bind(2, name);
  u.run();
  if (sqlite3_changes(db_) == 0) throw InputError("unknown user \"" + name + "\"");
  appendAudit(actor.name(), "password change", std::nullopt, "user \"" + name + "\" (unlocked)");
  t.commit();
}

std::vector<UserInfo> IncidentStore::users(const Actor& actor) const {
  requireRole(actor, Role::Supervisor, "list users");
  std::vector<UserInfo> out;
  Statement q(db_, "SELECT name, role, locked, failed_attempts, cameras FROM users ORDER BY name");
  while (q.step()) {
    UserInfo u;
    u.name = q.text(0);
    u.role = roleFromString(q.text(1));
    u.locked = q.integer(2) != 0;
    u.failedAttempts = static_cast<int>(q.integer(3));
    u.cameras = q.text(4);
    out.push_back(u);
  }
  return out;
}

// ---------------------------------------------------------------- incidents

std::int64_t IncidentStore::insert(const Actor& actor, const NewIncident& incident) {
  requireRole(actor, Role::Operator, "create incidents");
  checkInput(!incident.camera.empty(), "an incident needs a camera");
  checkInput(std::isfinite(incident.confidence) && incident.confidence >= 0 && incident.confidence <= 1,
             "confidence must lie in [0, 1], got " + std::to_string(incident.confidence));
  checkInput(incident.roi.width >= 0 && incident.roi.height >= 0, "the ROI has a negative size");
  if (!maySee(actor, incident.camera))
    throw PermissionError("user \"" + actor.name() + "\" may not log incidents for camera " + incident.camera);
  // Encoding and hashing happen before the transaction: the write lock is held briefly.
  for (size_t i = 0; i < incident.images.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      checkInput(incident.images[i].name != incident.images[j].name,
                 "two evidence images are named \"" + incident.images[i].name + "\"");
  // Each image is encoded and hashed on its own thread (PNG deflate dominates the insert).
  std::vector<std::future<EvidenceBlob>> encoding;
  for (const EvidenceImage& image : incident.images)
    encoding.push_back(std::async(std::launch::async, [&image] { return encodeImage(image); }));
  std::vector<EvidenceBlob> blobs;
  for (auto& f : encoding) blobs.push_back(f.get());
  Transaction t(db_);
  Statement ins(db_,
                "INSERT INTO incidents (time, operator, camera, roi_x, roi_y, roi_w, roi_h, verdict, shape, "
                "confidence, distances, reason, notes, tags, review, hold, clusters, vps, analysis, record_sha256) "
                "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, 'new', 0, ?15, ?16, ?17, '')");
  ins.bind(1, now()).bind(2, actor.name()).bind(3, incident.camera);
  ins.bind(4, incident.roi.x).bind(5, incident.roi.y).bind(6, incident.roi.width).bind(7, incident.roi.height);
  ins.bind(8, incident.verdict).bind(9, incident.shape).bind(10, incident.confidence);
  ins.bind(11, incident.distancesJson).bind(12, incident.reason).bind(13, incident.notes);
  ins.bind(14, incident.tags).bind(15, incident.clustersJson).bind(16, incident.vpsJson).bind(17, incident.analysisJson);
  ins.run();
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  std::string evidenceList;
  Statement ev(db_,
               "INSERT INTO evidence (incident_id, name, format, width, height, data, sha256) "
               "VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (const EvidenceBlob& b : blobs) {
    ev.reset();
    ev.bind(1, id).bind(2, b.name).bind(3, b.format).bind(4, b.width).bind(5, b.height).bindBlob(6, b.data).bind(7, b.sha256);
    ev.run();
    evidenceList += (evidenceList.empty() ? "" : ",") + b.name + ":" + b.sha256;
  }
  rehashRecord(id);
  Statement h(db_, "SELECT record_sha256 FROM incidents WHERE id = ?");
  h.bind(1, id);
  h.step();
  appendAudit(actor.name(), "create", id,
              "record=" + h.text(0) + " evidence=" + evidenceList + "; camera " + incident.camera +
                  ", verdict " + incident.verdict);
  t.commit();
  return id;
}

namespace {

IncidentSummary readSummary(const Statement& q) {
  IncidentSummary s;
  s.id = q.integer(0);
  s.time = q.text(1);
  s.operatorName = q.text(2);
  s.camera = q.text(3);
  s.verdict = q.text(4);
  s.confidence = q.real(5);
  s.review = reviewStateFromString(q.text(6));
  s.hold = q.integer(7) != 0;
  return s;
}

}  // namespace

IncidentPage IncidentStore::list(const Actor& actor, const IncidentFilter& filter) const {
  requireRole(actor, Role::Operator, "list incidents");
  std::string where = " WHERE 1";
  std::vector<std::string> params;
  if (filter.since) {
    detail::parseUtc(*filter.since);
    where += " AND time >= ?";
    params.push_back(*filter.since);
  }
  if (filter.until) {
    detail::parseUtc(*filter.until);
    where += " AND time < ?";
    params.push_back(*filter.until);
  }
  if (filter.camera) {
    where += " AND camera = ?";
    params.push_back(*filter.camera);
  }
  if (filter.verdict) {
    where += " AND verdict = ?";
    params.push_back(*filter.verdict);
  }
  if (filter.review) {
    where += " AND review = ?";
    params.push_back(toString(*filter.review));
  }
  if (filter.tag) {
    where += " AND instr(',' || tags || ',', ',' || ? || ',') > 0";
    params.push_back(*filter.tag);
  }
  if (!actor.cameras().empty()) {
    where += " AND camera IN (";
    const auto cams = splitList(actor.cameras());
    for (size_t i = 0; i < cams.size(); ++i) {
      where += i ? ", ?" : "?";
      params.push_back(cams[i]);
    }
    where += ")";
  }
  IncidentPage page;
  {
    Statement count(db_, "SELECT count(*) FROM incidents" + where);
    for (size_t i = 0; i < params.size(); ++i) count.bind(static_cast<int>(i + 1), params[i]);
    count.step();
    page.total = count.integer(0);
  }
  // The column comes from a fixed table, never from the caller's text.
  static const std::map<SortKey, const char*> kSortColumns = {
      {SortKey::Time, "time"},       {SortKey::Id, "id"},
      {SortKey::Operator, "operator"}, {SortKey::Camera, "camera"},
      {SortKey::Verdict, "verdict"},   {SortKey::Confidence, "confidence"},
      {SortKey::Review, "review"},     {SortKey::Hold, "hold"}};
  const std::string order = std::string(" ORDER BY ") + kSortColumns.at(filter.sortBy) +
                            (filter.ascending ? " ASC" : " DESC") + ", time DESC, id DESC";
  Statement q(db_,
              "SELECT id, time, operator, camera, verdict, confidence, review, hold FROM incidents" + where +
                  order + " LIMIT ? OFFSET ?");
  int k = 1;
  for (const std::string& p : params) q.bind(k++, p);
  q.bind(k++, static_cast<std::int64_t>(filter.limit));
  q.bind(k++, static_cast<std::int64_t>(std::max(0, filter.offset)));
  while (q.step()) page.incidents.push_back(readSummary(q));
  return page;
}

Incident IncidentStore::get(const Actor& actor, std::int64_t id, bool withBlobData) {
  requireRole(actor, Role::Operator, "view incidents");
  Incident inc;
  {
    Statement q(db_,
                "SELECT id, time, operator, camera, verdict, confidence, review, hold, roi_x, roi_y, roi_w, roi_h, "
                "shape, distances, reason, notes, tags, clusters, vps, record_sha256, analysis FROM incidents WHERE id = ?");
    q.bind(1, id);
    if (!q.step() || !maySee(actor, q.text(3))) throw InputError("no incident " + std::to_string(id));
    inc.summary = readSummary(q);
    inc.roi = cv::Rect(static_cast<int>(q.integer(8)), static_cast<int>(q.integer(9)),
                       static_cast<int>(q.integer(10)), static_cast<int>(q.integer(11)));
    inc.shape = q.text(12);
    inc.distancesJson = q.text(13);
    inc.reason = q.text(14);
    inc.notes = q.text(15);
    inc.tags = q.text(16);
    inc.clustersJson = q.text(17);
    inc.vpsJson = q.text(18);
    inc.recordSha256 = q.text(19);
    inc.analysisJson = q.text(20);
  }
  {
    Statement q(db_, std::string("SELECT name, format, width, height, sha256") + (withBlobData ? ", data" : "") +
                         " FROM evidence WHERE incident_id = ? ORDER BY rowid");
    q.bind(1, id);
    while (q.step()) {
      EvidenceBlob b;
      b.name = q.text(0);
      b.format = q.text(1);
      b.width = static_cast<int>(q.integer(2));
      b.height = static_cast<int>(q.integer(3));
      b.sha256 = q.text(4);
      if (withBlobData) b.data = q.blob(5);
      inc.evidence.push_back(std::move(b));
    }
  }
  Transaction t(db_);
  appendAudit(actor.name(), "view", id, withBlobData ? "with evidence" : "record");
  t.commit();
  return inc;
}

void IncidentStore::recordStationChange(const Actor& actor, const std::string& what,
                                        const std::string& before, const std::string& after) {
  requireRole(actor, Role::Technician, "change the station configuration");
  checkInput(!what.empty(), "a station change needs to say what changed");
  Transaction t(db_);
  appendAudit(actor.name(), "station change", std::nullopt, what + ": " + before + " -> " + after);
  t.commit();
}

void IncidentStore::recordCameraEvent(const Actor& actor, const std::string& camera, const std::string& event,
                                      const std::string& atUtc, const std::string& detail) {
  requireRole(actor, Role::Operator, "record camera events");
  checkInput(!camera.empty() && !event.empty(), "a camera event needs a camera and an event");
  checkInput(event.size() <= 32, "a camera event is a short word (offline, online, ...)");
  if (!maySee(actor, camera)) throw PermissionError("user \"" + actor.name() + "\" may not record events of camera " + camera);
  Transaction t(db_);
  appendAudit(actor.name(), "camera " + event, std::nullopt,
              "camera " + camera + " at " + atUtc + (detail.empty() ? "" : "; " + detail));
  t.commit();
}

void IncidentStore::addNote(const Actor& actor, std::int64_t id, const std::string& note) {
  requireRole(actor, Role::Operator, "add notes");
  checkInput(!note.empty(), "the note is empty");
  Transaction t(db_);
  Statement q(db_, "SELECT camera FROM incidents WHERE id = ?");
  q.bind(1, id);
  if (!q.step() || !maySee(actor, q.text(0))) throw InputError("no incident " + std::to_string(id));
  Statement u(db_,
              "UPDATE incidents SET notes = notes || CASE WHEN notes = '' THEN '' ELSE char(10) END || ? "
              "WHERE id = ?");
  u.bind(1, "[" + now() + " " + actor.name() + "] " + note).bind(2, id);
  u.run();
  rehashRecord(id);
  Statement h(db_, "SELECT record_sha256 FROM incidents WHERE id = ?");
  h.bind(1, id);
  h.step();
  appendAudit(actor.name(), "note", id, "record=" + h.text(0) + "; note of " + std::to_string(note.size()) + " bytes");
  t.commit();
}

void IncidentStore::setReview(const Actor& actor, std::int64_t id, ReviewState state) {
  requireRole(actor, Role::Supervisor, "review incidents");
  Transaction t(db_);
  Statement u(db_, "UPDATE incidents SET review = ? WHERE id = ?");
  u.bind(1, std::string(toString(state))).bind(2, id);
  u.run();
  if (sqlite3_changes(db_) == 0) throw InputError("no incident " + std::to_string(id));
  rehashRecord(id);
  Statement h(db_, "SELECT record_sha256 FROM incidents WHERE id = ?");
  h.bind(1, id);
  h.step();
  appendAudit(actor.name(), "review", id, "record=" + h.text(0) + "; " + toString(state));
  t.commit();
}

void IncidentStore::setHold(const Actor& actor, std::int64_t id, bool hold) {
  requireRole(actor, Role::Supervisor, "put incidents on evidence hold");
  Transaction t(db_);
  Statement u(db_, "UPDATE incidents SET hold = ? WHERE id = ?");
  u.bind(1, hold ? 1 : 0).bind(2, id);
  u.run();
  if (sqlite3_changes(db_) == 0) throw InputError("no incident " + std::to_string(id));
  rehashRecord(id);
  Statement h(db_, "SELECT record_sha256 FROM incidents WHERE id = ?");
  h.bind(1, id);
  h.step();
  appendAudit(actor.name(), hold ? "hold" : "release hold", id, "record=" + h.text(0));
  t.commit();
}

PurgeResult IncidentStore::purge(const Actor& actor, double days) {
  requireRole(actor, Role::Supervisor, "purge incidents");
  checkInput(std::isfinite(days) && days >= 0, "--older-than must be a number of days >= 0");
  auto fileBytes = [this] {
    Statement q(db_, "SELECT page_count * page_size FROM pragma_page_count(), pragma_page_size()");
    q.step();
    return q.integer(0);
  };
  PurgeResult result;
  result.bytesBefore = fileBytes();
  const std::string cutoff = detail::formatUtc(detail::parseUtc(now()) - days * 86400.0);
  {
    Transaction t(db_);
    std::string ids;
    {
      Statement q(db_, "SELECT id FROM incidents WHERE time < ? AND hold = 0 ORDER BY id");
      q.bind(1, cutoff);
      while (q.step()) {
        ids += (ids.empty() ? "" : ",") + std::to_string(q.integer(0));
        ++result.purged;
      }
    }
    {
      Statement q(db_, "SELECT count(*) FROM incidents WHERE time < ? AND hold = 1");
      q.bind(1, cutoff);
      q.step();
      result.keptOnHold = q.integer(0);
    }
    Statement d(db_, "DELETE FROM incidents WHERE time < ? AND hold = 0");
    d.bind(1, cutoff);
    d.run();
    appendAudit(actor.name(), "purge", std::nullopt,
                "older than " + std::to_string(days) + " days (before " + cutoff + "): " +
                    std::to_string(result.purged) + " purged [" + ids + "], " +
                    std::to_string(result.keptOnHold) + " kept on evidence hold");
    t.commit();
  }
  // Reclaim the space: free pages go back to the file system.
  exec(db_, "PRAGMA incremental_vacuum", "reclaiming space");
  exec(db_, "PRAGMA wal_checkpoint(TRUNCATE)", "checkpointing");
  result.bytesAfter = fileBytes();
  return result;
}

std::vector<AuditRow> IncidentStore::audit(const Actor& actor, std::optional<std::int64_t> incidentId) const {
  requireRole(actor, Role::Supervisor, "read the audit trail");
  std::vector<AuditRow> rows;
  Statement q(db_, std::string("SELECT seq, time, actor, action, incident_id, detail, prev_sha256, sha256 FROM audit") +
                       (incidentId ? " WHERE incident_id = ?" : "") + " ORDER BY seq");
  if (incidentId) q.bind(1, *incidentId);
  while (q.step()) {
    AuditRow r;
    r.seq = q.integer(0);
    r.time = q.text(1);
    r.actor = q.text(2);
    r.action = q.text(3);
    if (!q.isNull(4)) r.incidentId = q.integer(4);
    r.detail = q.text(5);
    r.prevSha256 = q.text(6);
    r.sha256 = q.text(7);
    rows.push_back(r);
  }
  return rows;
}

std::vector<std::string> IncidentStore::cameras(const Actor& actor) const {
  requireRole(actor, Role::Operator, "list cameras");
  std::vector<std::string> out;
  Statement q(db_, "SELECT DISTINCT camera FROM incidents ORDER BY camera");
  while (q.step())
    if (maySee(actor, q.text(0))) out.push_back(q.text(0));
  return out;
}

void IncidentStore::recordReport(const Actor& actor, std::int64_t id, const std::string& file,
                                 const std::string& sha256) {
  requireRole(actor, Role::Supervisor, "make incident reports");
  Transaction t(db_);
  Statement q(db_, "SELECT record_sha256 FROM incidents WHERE id = ?");
  q.bind(1, id);
  if (!q.step()) throw InputError("no incident " + std::to_string(id));
  appendAudit(actor.name(), "report", id, "record=" + q.text(0) + "; PDF " + file + " sha256=" + sha256);
  t.commit();
}

VerifyReport IncidentStore::verify() const { return detail::verifyDatabase(db_); }

}  // namespace vigil::incidents
