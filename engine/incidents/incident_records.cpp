// The incident store's incidents: insert, list, view, notes, review, hold, retention, the
// audit trail, station events. Backend-neutral (db.h).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <future>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "canonical.h"
#include "db.h"
#include "schema.h"
#include "store_internal.h"
#include "utc_time.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/incidents/sha256.h"

namespace vigil::incidents {

using detail::Params;
using detail::Row;
using detail::Tx;
using detail::Value;

namespace {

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

IncidentSummary readSummary(const Row& q) {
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

std::vector<std::string> recordColumnNames(bool withAnalysis) {
  std::vector<std::string> names = detail::splitList(detail::kRecordColumns);
  for (std::string& n : names) n.erase(0, n.find_first_not_of(' '));
  if (withAnalysis) names.push_back(detail::kAnalysisColumn);
  return names;
}

// The INSERTs of an incident's record and evidence into `writes`, for the open transaction
// (the id is taken now); returns the id and the record hash, computed here over the values as
// typed: a workstation never updates its own row (on PostgreSQL it may not).
std::pair<std::int64_t, std::string> recordWrites(detail::Db& db, const std::string& operatorName,
                                                  const std::string& time, const NewIncident& incident,
                                                  const std::vector<EvidenceBlob>& blobs,
                                                  std::vector<detail::Batched>& writes) {
  const std::int64_t id = db.nextIncidentId();
  const bool withAnalysis = db.hasAnalysisColumn();
  std::vector<Value> values = {Value(id), Value(time), Value(operatorName), Value(incident.camera),
                               Value(incident.roi.x), Value(incident.roi.y), Value(incident.roi.width),
                               Value(incident.roi.height), Value(incident.verdict), Value(incident.shape),
                               Value(incident.confidence), Value(incident.distancesJson), Value(incident.reason),
                               Value(incident.notes), Value(incident.tags), Value("new"), Value(0),
                               Value(incident.clustersJson), Value(incident.vpsJson)};
  if (withAnalysis) values.push_back(Value(incident.analysisJson));
  const Row record = detail::makeRow(recordColumnNames(withAnalysis), values);
  const std::string recordHash = detail::rowSha256(record);
  Params p = values;
  p.push_back(Value(recordHash));
  std::string placeholders;
  for (size_t k = 1; k <= p.size(); ++k) placeholders += (k > 1 ? ", ?" : "?") + std::to_string(k);
  writes.push_back({"INSERT INTO incidents (" + detail::recordColumns(db) + ", record_sha256) VALUES (" +
                        placeholders + ")",
                    std::move(p)});
  int ord = 0;
  for (const EvidenceBlob& b : blobs) {
    Params e = {id, b.name, b.format, b.width, b.height, Value::blob(b.data), b.sha256};
    if (db.postgres()) e.push_back(ord++);
    writes.push_back({db.postgres() ? "INSERT INTO evidence (incident_id, name, format, width, height, data, sha256, ord) "
                                      "VALUES (?, ?, ?, ?, ?, ?, ?, ?)"
                                    : "INSERT INTO evidence (incident_id, name, format, width, height, data, sha256) "
                                      "VALUES (?, ?, ?, ?, ?, ?, ?)",
                      std::move(e)});
  }
  return {id, recordHash};
}

}  // namespace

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
  Tx t(*db_);
  std::vector<detail::Batched> writes;
  const auto [id, recordHash] = recordWrites(*db_, actor.name(), now(), incident, blobs, writes);
  std::string evidenceList;
  for (const EvidenceBlob& b : blobs) evidenceList += (evidenceList.empty() ? "" : ",") + b.name + ":" + b.sha256;
  const std::string auditDetail = "record=" + recordHash + " evidence=" + evidenceList + "; camera " +
                                  incident.camera + ", verdict " + incident.verdict;
  if (const std::optional<detail::Batched> lock = db_->auditChainLock()) {
    // PostgreSQL, two round trips: the id (with BEGIN); then the record, its evidence, the
    // chain's lock, the audit row the server chains and hashes, and COMMIT, pipelined. The
    // lock is held from the server taking it to the commit's flush, never across a round trip.
    // The row's time is the workstation's clock when it sent it (the clocks of two
    // workstations were never in step).
    writes.push_back(*lock);
    writes.push_back(detail::auditAppendInServer(now(), actor.name(), "create", id, auditDetail));
    t.commitAfter(writes);
    return id;
  }
  // SQLite: the transaction's write lock serialises; the head is read and the row hashed here.
  writes.push_back({detail::kAuditHead, {}});
  const std::vector<std::vector<Row>> answers = db_->batch(writes);
  const std::vector<Row>& head = answers.back();
  t.commitAfter({detail::auditAppend(head.empty() ? nullptr : &head.front(), now(), actor.name(), "create", id,
                                     auditDetail)});
  return id;
}

std::pair<std::int64_t, std::string> IncidentStore::insertRecord(const std::string& operatorName, const std::string& time,
                                                                 const NewIncident& incident,
                                                                 const std::vector<EvidenceBlob>& blobs) {
  std::vector<detail::Batched> writes;
  const auto result = recordWrites(*db_, operatorName, time, incident, blobs, writes);
  db_->batch(writes);
  return result;
}

std::int64_t IncidentStore::forward(const Actor& actor, const Incident& spooled, const std::string& station,
                                    const std::string& origin) {
  requireRole(actor, Role::Operator, "forward incidents");
  checkInput(!station.empty() && !origin.empty(), "a forwarded incident needs its station and origin");
  detail::parseUtc(spooled.summary.time);
  for (const EvidenceBlob& b : spooled.evidence)
    checkInput(sha256Hex(b.data) == b.sha256, "spooled evidence " + b.name + " does not match its sha256; not forwarded");
  const std::string detailText = "forwarded from " + station + ": " + origin;
  Tx t(*db_);
  // Once only: the chain lock makes the check and the insert one step for every forwarder.
  db_->lockAuditChain();
  Row already;
  if (db_->one("SELECT incident_id FROM audit WHERE action = ? AND detail = ?", {"forwarded", detailText}, already))
    return already.integer(0);
  NewIncident fields;
  fields.camera = spooled.summary.camera;
  fields.roi = spooled.roi;
  fields.verdict = spooled.summary.verdict;
  fields.shape = spooled.shape;
  fields.confidence = spooled.summary.confidence;
  fields.distancesJson = spooled.distancesJson;
  fields.reason = spooled.reason;
  fields.notes = spooled.notes;
  fields.tags = spooled.tags;
  fields.clustersJson = spooled.clustersJson;
  fields.vpsJson = spooled.vpsJson;
  fields.analysisJson = spooled.analysisJson;
  const auto [id, recordHash] = insertRecord(spooled.summary.operatorName, spooled.summary.time, fields, spooled.evidence);
  std::string evidenceList;
  for (const EvidenceBlob& b : spooled.evidence) evidenceList += (evidenceList.empty() ? "" : ",") + b.name + ":" + b.sha256;
  appendAudit(spooled.summary.operatorName, "create", id,
              "record=" + recordHash + " evidence=" + evidenceList + "; camera " + fields.camera + ", verdict " +
                  fields.verdict + "; recorded offline at " + spooled.summary.time);
  appendAudit(actor.name(), "forwarded", id, detailText);
  t.commit();
  return id;
}

IncidentPage IncidentStore::list(const Actor& actor, const IncidentFilter& filter) const {
  requireRole(actor, Role::Operator, "list incidents");
  std::string where = " WHERE 1 = 1";
  Params params;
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
    where += db_->postgres() ? " AND position((','::bytea || ? || ','::bytea) in (','::bytea || tags || ','::bytea)) > 0"
                             : " AND instr(',' || tags || ',', ',' || ? || ',') > 0";
    params.push_back(*filter.tag);
  }
  if (!actor.cameras().empty()) {
    where += " AND camera IN (";
    const auto cams = detail::splitList(actor.cameras());
    for (size_t i = 0; i < cams.size(); ++i) {
      where += i ? ", ?" : "?";
      params.push_back(cams[i]);
    }
    where += ")";
  }
  IncidentPage page;
  page.total = db_->scalarInt("SELECT count(*) FROM incidents" + where, params);
  // The column comes from a fixed table, never from the caller's text.
  static const std::map<SortKey, const char*> kSortColumns = {
      {SortKey::Time, "time"},       {SortKey::Id, "id"},
      {SortKey::Operator, "operator"}, {SortKey::Camera, "camera"},
      {SortKey::Verdict, "verdict"},   {SortKey::Confidence, "confidence"},
      {SortKey::Review, "review"},     {SortKey::Hold, "hold"}};
  const std::string order = std::string(" ORDER BY ") + kSortColumns.at(filter.sortBy) +
                            (filter.ascending ? " ASC" : " DESC") + ", time DESC, id DESC";
  // A negative limit is every match (PostgreSQL: LIMIT NULL).
  params.push_back(filter.limit < 0 && db_->postgres() ? Value() : Value(static_cast<std::int64_t>(filter.limit)));
  params.push_back(static_cast<std::int64_t>(std::max(0, filter.offset)));
  db_->query("SELECT id, time, operator, camera, verdict, confidence, review, hold FROM incidents" + where + order +
                 " LIMIT ? OFFSET ?",
             params, [&page](const Row& r) { page.incidents.push_back(readSummary(r)); });
  return page;
}

Incident IncidentStore::get(const Actor& actor, std::int64_t id, bool withBlobData) {
  requireRole(actor, Role::Operator, "view incidents");
  Incident inc;
  {
    Row q;
    if (!db_->one("SELECT id, time, operator, camera, verdict, confidence, review, hold, roi_x, roi_y, roi_w, roi_h, "
                  "shape, distances, reason, notes, tags, clusters, vps, record_sha256, " +
                      std::string(db_->hasAnalysisColumn() ? "analysis" : "''") + " FROM incidents WHERE id = ?",
                  {id}, q) ||
        !maySee(actor, q.text(3)))
      throw InputError("no incident " + std::to_string(id));
    inc.summary = readSummary(q);
    detail::readIncidentRecord(q, inc);
  }
  db_->query(std::string("SELECT name, format, width, height, sha256") + (withBlobData ? ", data" : "") +
                 " FROM evidence WHERE incident_id = ? ORDER BY " + (db_->postgres() ? "ord" : "rowid"),
             {id}, [&](const Row& q) { inc.evidence.push_back(detail::readEvidenceRow(q, withBlobData)); });
  Tx t(*db_);
  appendAudit(actor.name(), "view", id, withBlobData ? "with evidence" : "record");
  t.commit();
  return inc;
}

void IncidentStore::recordStationChange(const Actor& actor, const std::string& what,
                                        const std::string& before, const std::string& after) {
  requireRole(actor, Role::Technician, "change the station configuration");
  checkInput(!what.empty(), "a station change needs to say what changed");
  Tx t(*db_);
  appendAudit(actor.name(), "station change", std::nullopt, what + ": " + before + " -> " + after);
  t.commit();
}

void IncidentStore::recordCameraEvent(const Actor& actor, const std::string& camera, const std::string& event,
                                      const std::string& atUtc, const std::string& detail) {
  requireRole(actor, Role::Operator, "record camera events");
  checkInput(!camera.empty() && !event.empty(), "a camera event needs a camera and an event");
  checkInput(event.size() <= 32, "a camera event is a short word (offline, online, ...)");
  if (!maySee(actor, camera)) throw PermissionError("user \"" + actor.name() + "\" may not record events of camera " + camera);
  Tx t(*db_);
  appendAudit(actor.name(), "camera " + event, std::nullopt,
              "camera " + camera + " at " + atUtc + (detail.empty() ? "" : "; " + detail));
  t.commit();
}

void IncidentStore::addNote(const Actor& actor, std::int64_t id, const std::string& note) {
  requireRole(actor, Role::Operator, "add notes");
  checkInput(!note.empty(), "the note is empty");
  Tx t(*db_);
  // Changes of a record are serialised with the chain: the row read here stays as read.
  db_->lockAuditChain();
  Row r;
  if (!db_->one("SELECT " + detail::recordColumns(*db_) + " FROM incidents WHERE id = ?", {id}, r) ||
      !maySee(actor, r.text(3)))
    throw InputError("no incident " + std::to_string(id));
  const std::string line = "[" + now() + " " + actor.name() + "] " + note;
  size_t notes = 0;
  while (r.name(notes) != "notes") ++notes;
  const std::string before = r.text(notes);
  r.values[notes] = Value(before.empty() ? line : before + "\n" + line);
  const std::string hash = detail::rowSha256(r);
  // A workstation on PostgreSQL may only append, through vigil_append_note.
  if (db_->postgres())
    db_->all("SELECT vigil_append_note(?, ?, ?)", {id, line, hash});
  else
    db_->run("UPDATE incidents SET notes = ?, record_sha256 = ? WHERE id = ?", {r.text(notes), hash, id});
  appendAudit(actor.name(), "note", id, "record=" + hash + "; note of " + std::to_string(note.size()) + " bytes");
  t.commit();
}

void IncidentStore::setReview(const Actor& actor, std::int64_t id, ReviewState state) {
  requireRole(actor, Role::Supervisor, "review incidents");
  Tx t(*db_);
  db_->lockAuditChain();
  if (db_->run("UPDATE incidents SET review = ? WHERE id = ?", {toString(state), id}) == 0)
    throw InputError("no incident " + std::to_string(id));
  const std::string hash = rehashRecord(id);
  appendAudit(actor.name(), "review", id, "record=" + hash + "; " + toString(state));
  t.commit();
}

void IncidentStore::setHold(const Actor& actor, std::int64_t id, bool hold) {
  requireRole(actor, Role::Supervisor, "put incidents on evidence hold");
  Tx t(*db_);
  db_->lockAuditChain();
  if (db_->run("UPDATE incidents SET hold = ? WHERE id = ?", {hold ? 1 : 0, id}) == 0)
    throw InputError("no incident " + std::to_string(id));
  const std::string hash = rehashRecord(id);
  appendAudit(actor.name(), hold ? "hold" : "release hold", id, "record=" + hash);
  t.commit();
}

PurgeResult IncidentStore::purge(const Actor& actor, double days) {
  requireRole(actor, Role::Supervisor, "purge incidents");
  checkInput(std::isfinite(days) && days >= 0, "--older-than must be a number of days >= 0");
  PurgeResult result;
  result.bytesBefore = db_->sizeBytes();
  const std::string cutoff = detail::formatUtc(detail::parseUtc(now()) - days * 86400.0);
  {
    Tx t(*db_);
    db_->lockAuditChain();
    std::string ids;
    db_->query("SELECT id FROM incidents WHERE time < ? AND hold = 0 ORDER BY id", {cutoff}, [&](const Row& q) {
      ids += (ids.empty() ? "" : ",") + std::to_string(q.integer(0));
      ++result.purged;
    });
    result.keptOnHold = db_->scalarInt("SELECT count(*) FROM incidents WHERE time < ? AND hold = 1", {cutoff});
    db_->run("DELETE FROM incidents WHERE time < ? AND hold = 0", {cutoff});
    appendAudit(actor.name(), "purge", std::nullopt,
                "older than " + std::to_string(days) + " days (before " + cutoff + "): " +
                    std::to_string(result.purged) + " purged [" + ids + "], " +
                    std::to_string(result.keptOnHold) + " kept on evidence hold");
    t.commit();
  }
  db_->reclaimSpace();
  result.bytesAfter = db_->sizeBytes();
  return result;
}

std::vector<AuditRow> IncidentStore::audit(const Actor& actor, std::optional<std::int64_t> incidentId) const {
  requireRole(actor, Role::Supervisor, "read the audit trail");
  std::vector<AuditRow> rows;
  Params p;
  if (incidentId) p.push_back(*incidentId);
  db_->query(std::string("SELECT seq, time, actor, action, incident_id, detail, prev_sha256, sha256 FROM audit") +
                 (incidentId ? " WHERE incident_id = ?" : "") + " ORDER BY seq",
             p, [&rows](const Row& q) {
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
             });
  return rows;
}

std::vector<std::string> IncidentStore::cameras(const Actor& actor) const {
  requireRole(actor, Role::Operator, "list cameras");
  std::vector<std::string> out;
  db_->query("SELECT DISTINCT camera FROM incidents ORDER BY camera", {}, [&](const Row& q) {
    if (maySee(actor, q.text(0))) out.push_back(q.text(0));
  });
  return out;
}

void IncidentStore::recordReport(const Actor& actor, std::int64_t id, const std::string& file,
                                 const std::string& sha256) {
  requireRole(actor, Role::Supervisor, "make incident reports");
  Tx t(*db_);
  Row q;
  if (!db_->one("SELECT record_sha256 FROM incidents WHERE id = ?", {id}, q)) throw InputError("no incident " + std::to_string(id));
  appendAudit(actor.name(), "report", id, "record=" + q.text(0) + "; PDF " + file + " sha256=" + sha256);
  t.commit();
}

}  // namespace vigil::incidents
