// vigil-cli incidents demo|list|show|review|hold|note|export|verify|purge|users|key|migrate: the
// incident log (engine/incidents). Every --db takes a file (SQLite) or a libpq URI
// "postgresql://..." (PostgreSQL, also multi-host).
//
// Who acts: --user NAME, with the password in the environment variable VIGIL_PASSWORD or,
// when it is unset, on the first line of stdin. Without --user the command acts as the demo
// operator "demo" (password VIGIL_PASSWORD, or the built-in demo password) that
// `incidents demo` creates in a database with no user: demo databases only; on a station
// create an admin first (`incidents users add NAME --role admin`, password on stdin) and
// never use the demo account.
// New passwords (users add, users passwd) are read from the next line of stdin.
// Exit codes: 0 ok, 2 bad input (one line on stderr: wrong password, missing right, full
// disk, locked database, not a database), 3 verify found problems, 1 internal error.

#include <unistd.h>

#include <iostream>
#include <optional>

#include "command.h"
#include "demo_incidents.h"
#include "vigil/core/display_text.h"
#include "vigil/core/error.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/incidents/migrate.h"
#include "vigil/incidents/spool.h"
#include "vigil/incidents/station_key.h"

#ifdef VIGIL_HAVE_REPORT
#include <QGuiApplication>
#include <QString>

#include <cstdio>
#include <filesystem>

#include "report_from_store.h"
#endif

namespace vigil::cli {
namespace {

using namespace vigil::incidents;

constexpr const char* kDemoUser = "demo";
constexpr const char* kDemoPassword = "vigil-demo-operator";

// JSON text that never throws on invalid UTF-8 in stored strings (shown replaced).
void printJsonSafe(const nlohmann::json& j) {
  std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
}

std::string readStdinLine(const char* what) {
  std::string line;
  if (!std::getline(std::cin, line))
    throw InputError(std::string("no ") + what + " on stdin (set VIGIL_PASSWORD or pipe it in)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

nlohmann::json jsonOrText(const std::string& text) {
  auto j = nlohmann::json::parse(text, nullptr, false);
  return j.is_discarded() ? nlohmann::json(text) : j;
}

nlohmann::json summaryJson(const IncidentSummary& s) {
  return {{"id", s.id},           {"time", s.time},
          {"operator", s.operatorName}, {"camera", s.camera},
          {"verdict", s.verdict}, {"confidence", s.confidence},
          {"review", toString(s.review)}, {"hold", s.hold}};
}

class IncidentsCommand : public Command {
 public:
  const char* name() const override { return "incidents"; }
  const char* description() const override {
    return "The incident log: demo, list, show, review, hold, note, export, verify, purge, users, key, migrate";
  }

  void define(CLI::App& app) override {
    app.require_subcommand(1);
    auto db = [this](CLI::App* sub) {
      sub->add_option("--db", db_,
                      "Incident log: a database file (created mode 600) or a postgresql:// URI")
          ->required();
      sub->add_option("--user", user_, "Acting user (password: VIGIL_PASSWORD or stdin); default: demo");
      sub->add_flag("--json", json_, "Print JSON");
    };
    // A subcommand on one incident: the log's options, then its ID.
    auto onIncident = [this, &app, &db](const char* name, const char* description) {
      CLI::App* sub = app.add_subcommand(name, description);
      db(sub);
      sub->add_option("ID", id_, "Incident id")->required();
      return sub;
    };
    demo_ = app.add_subcommand("demo", "Append N incidents rendered by the simulated station");
    db(demo_);
    demo_->add_option("--count", count_, "Number of incidents (1..100000)")->required();
    demo_->add_option("--seed", seed_, "First scene seed (default 1)");
    demo_->add_option("--width", width_, "Frame width (default 320)");
    demo_->add_option("--height", height_, "Frame height (default 240)");
    demo_->add_option("--camera", camera_, "Camera name (default sim-station-1)");
    demo_->add_option("--spool", spool_,
                      "Local SQLite spool: used while the --db server cannot be reached, forwarded (in order) "
                      "once it can");

    list_ = app.add_subcommand("list", "List incidents, newest first");
    db(list_);
    list_->add_option("--since", since_, "From this UTC time (2026-12-01 or 2026-12-01T08:00:00Z)");
    list_->add_option("--until", until_, "Before this UTC time");
    list_->add_option("--camera", filterCamera_, "Only this camera");
    list_->add_option("--verdict", verdict_, "Only this verdict (knife, umbrella, uncertain)");
    list_->add_flag("--reviewed", reviewed_, "Only reviewed incidents");
    list_->add_option("--review", reviewState_, "Only this review state (new, reviewed, escalated)");
    list_->add_option("--tag", tag_, "Only incidents with this tag");
    list_->add_option("--limit", limit_, "At most N incidents (default: every match)");
    list_->add_option("--offset", offset_, "Skip the first N matches");

    show_ = onIncident("show", "Show one incident (its evidence hashes, not the images)");

    review_ = onIncident("review", "Set the review state (supervisor)");
    review_->add_option("--state", reviewState_, "new, reviewed or escalated")->required();

    hold_ = onIncident("hold", "Put an incident on evidence hold (supervisor)");
    hold_->add_flag("--release", release_, "Release the hold instead");

    note_ = onIncident("note", "Append a note to an incident");
    note_->add_option("--text", text_, "The note")->required();

    export_ = onIncident("export", "Export one incident as a signed SQLite evidence file (supervisor)");
    export_->add_option("--out", out_, "Evidence file to create (never overwritten)")->required();
    export_->add_option("--pdf", pdf_, "Also write a PDF report (never overwritten; audited)");
    export_->add_option("--station-key", stationKey_,
                        "Station signing key (created mode 600; default: beside the --db file; needed for a URI)");

    verify_ = app.add_subcommand("verify", "Verify an evidence file or an incident database (exit 3 on a mismatch)");
    verify_->add_option("FILE", file_, "Evidence file, incident database or postgresql:// URI")->required();
    verify_->add_flag("--json", json_, "Print JSON");
    verify_->add_option("--db", db_, "Check the signer against this log's station keys (current and retired)");
    verify_->add_option("--station-key", stationKey_, "Check the signer against this station key and its retired ones");

    key_ = app.add_subcommand("key", "The station signing key: show, rotate (supervisor)");
    key_->require_subcommand(1);
    keyShow_ = key_->add_subcommand("show", "The current key's fingerprint and the retired ones");
    keyRotate_ = key_->add_subcommand(
        "rotate", "Retire the station key and make a new one (supervisor; audited; old exports keep verifying)");
    for (CLI::App* sub : {keyShow_, keyRotate_}) {
      db(sub);
      sub->add_option("--station-key", stationKey_, "The station key (default: beside the --db file; needed for a URI)");
    }

    purge_ = app.add_subcommand("purge", "Delete incidents older than DAYS, except those on hold (supervisor)");
    db(purge_);
    purge_->add_option("--older-than", days_, "Age in days (policy default 31)")->required();

    users_ = app.add_subcommand("users", "Users and roles: add, passwd, role, list");
    users_->require_subcommand(1);
    usersAdd_ = users_->add_subcommand("add", "Add a user (admin; the first user needs no login); password on stdin");
    usersPasswd_ = users_->add_subcommand("passwd", "Set a password (own, or anyone's as admin; unlocks); on stdin");
    usersRole_ = users_->add_subcommand("role", "Change a user's role (admin)");
    usersList_ = users_->add_subcommand("list", "List users (supervisor)");
    for (CLI::App* sub : {usersAdd_, usersPasswd_, usersRole_}) {
      db(sub);
      sub->add_option("NAME", name_, "User name")->required();
      sub->add_flag("--password-stdin", passwordStdin_, "Read the new password from stdin (the default)");
    }
    db(usersList_);
    usersAdd_->add_option("--role", role_, "operator, technician, supervisor or admin")->required();
    usersAdd_->add_option("--cameras", cameras_, "Comma-separated cameras the user may see (default all)");
    usersRole_->add_option("--role", role_, "operator, technician, supervisor or admin")->required();

    migrate_ = app.add_subcommand(
        "migrate", "Copy a whole log to another (file or postgresql:// URI), verified, resumable (exit 3 on a mismatch)");
    migrate_->add_option("FROM", file_, "The log to copy (file or URI); it must verify")->required();
    migrate_->add_option("TO", out_, "The target (file or URI): new, or an earlier partial copy")->required();
    migrate_->add_flag("--json", json_, "Print JSON");
  }

  int run() override {
    if (verify_->parsed()) return verify();
    if (migrate_->parsed()) return migrate();
    if (demo_->parsed() && !spool_.empty()) return demoWithSpool();
    IncidentStore store(db_);
    if (demo_->parsed()) return demo(store);
    if (usersAdd_->parsed() && !store.hasUsers()) {
      const std::string password = readStdinLine("password for the new user");
      store.bootstrapUser(name_, roleFromString(role_), password);
      return done({{"user", name_}, {"role", role_}, {"first_user", true}});
    }
    if (keyShow_->parsed()) return showKeys();
    const Actor actor = login(store);
    if (keyRotate_->parsed()) {
      const KeyRotation r = store.rotateStationKey(actor, keyPath());
      return done({{"retired", r.retiredFingerprint}, {"station_key", r.newFingerprint}, {"retired_utc", r.retiredUtc}});
    }
    if (list_->parsed()) return list(store, actor);
    if (show_->parsed()) return show(store, actor);
    if (review_->parsed()) {
      store.setReview(actor, id_, reviewStateFromString(reviewState_));
      return done({{"id", id_}, {"review", reviewState_}});
    }
    if (hold_->parsed()) {
      store.setHold(actor, id_, !release_);
      return done({{"id", id_}, {"hold", !release_}});
    }
    if (note_->parsed()) {
      store.addNote(actor, id_, text_);
      return done({{"id", id_}, {"noted", text_.size()}});
    }
    if (export_->parsed()) return exportIncident(store, actor);
    if (purge_->parsed()) {
      const PurgeResult r = store.purge(actor, days_);
      return done({{"purged", r.purged}, {"kept_on_hold", r.keptOnHold}, {"bytes_before", r.bytesBefore},
                   {"bytes_after", r.bytesAfter}});
    }
    if (usersAdd_->parsed()) {
      store.addUser(actor, name_, roleFromString(role_), readStdinLine("password for the new user"), cameras_);
      return done({{"user", name_}, {"role", role_}});
    }
    if (usersPasswd_->parsed()) {
      store.setPassword(actor, name_, readStdinLine("new password"));
      return done({{"user", name_}, {"password", "changed"}});
    }
    if (usersRole_->parsed()) {
      store.setRole(actor, name_, roleFromString(role_));
      return done({{"user", name_}, {"role", role_}});
    }
    if (usersList_->parsed()) {
      nlohmann::json users = nlohmann::json::array();
      for (const UserInfo& u : store.users(actor))
        users.push_back({{"name", u.name}, {"role", toString(u.role)}, {"locked", u.locked},
                         {"failed_attempts", u.failedAttempts}, {"cameras", u.cameras}});
      return done({{"users", users}});
    }
    throw InputError("no incidents subcommand given (see incidents --help)");
  }

 private:
  int done(const nlohmann::json& result) {
    if (json_) {
      printJsonSafe(result);
    } else {
      for (auto it = result.begin(); it != result.end(); ++it)
        std::cout << it.key() << ": " << it.value().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
      std::cout << std::flush;
    }
    return 0;
  }

  Actor login(IncidentStore& store) {
    const char* env = std::getenv("VIGIL_PASSWORD");
    if (user_.empty()) return store.login(kDemoUser, env ? env : kDemoPassword);
    if (env) return store.login(user_, env);
    return store.login(user_, readStdinLine("password"));
  }

  // The evidence file, and with --pdf the report. Every check on the PDF's path comes first;
  // should the PDF still fail, the evidence file made by this call is removed again.
  int exportIncident(IncidentStore& store, const Actor& actor) {
    if (!pdf_.empty()) checkPdfTarget();
    const StationKey key = StationKey::loadOrCreate(keyPath());
    const ExportResult r = store.exportIncident(actor, id_, out_, key);
    nlohmann::json result = {{"incident", id_}, {"file", r.file}, {"manifest_sha256", r.manifestSha256},
                             {"station_key", r.stationKeyFingerprint}};
    if (!pdf_.empty()) {
      try {
        writePdf(store, actor, r, result);
      } catch (...) {
        std::remove(r.file.c_str());
        throw;
      }
    }
    return done(result);
  }

#ifdef VIGIL_HAVE_REPORT
  void checkPdfTarget() {
    checkInput(std::filesystem::absolute(pdf_) != std::filesystem::absolute(out_),
               "--pdf and --out name the same file");
    report::checkReportTarget(QString::fromStdString(pdf_));
  }
  // Qt's PDF writer needs a QGuiApplication: one on the offscreen platform, made only here.
  void writePdf(IncidentStore& store, const Actor& actor, const ExportResult& r, nlohmann::json& result) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    // Qt's own notes (no runtime folder, font fallbacks) would break the one-line error
    // rule; every failure that matters reaches the user as an exception.
    qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& text) {
      if (type == QtCriticalMsg || type == QtFatalMsg) std::fprintf(stderr, "vigil-cli: %s\n", qPrintable(text.simplified()));
    });
    static int argc = 1;
    static char name[] = "vigil-cli";
    static char* argv[] = {name, nullptr};
    QGuiApplication app(argc, argv);
    const report::ReportResult pdf =
        report::writeReportFromStore(store, actor, id_, QString::fromStdString(pdf_), r);
    result["pdf"] = pdf.file.toStdString();
    result["pdf_sha256"] = pdf.sha256.toStdString();
    result["pdf_pages"] = pdf.pages;
  }
#else
  void checkPdfTarget() { throw InputError("--pdf: this vigil-cli was built without Qt (no PDF writer)"); }
  void writePdf(IncidentStore&, const Actor&, const ExportResult&, nlohmann::json&) {}
#endif

  int demo(IncidentStore& store) {
    checkInput(count_ >= 1 && count_ <= 100000, "--count must lie in 1..100000, got " + std::to_string(count_));
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL, "--seed must lie in 0..4294967295");
    checkInput(width_ >= 64 && height_ >= 48 && width_ <= 4096 && height_ <= 4096,
               "demo frames must be 64×48 to 4096×4096, got " + sizeToString(width_, height_));
    const char* env = std::getenv("VIGIL_PASSWORD");
    std::optional<Actor> actor;
    if (!store.hasUsers())
      actor = store.bootstrapUser(user_.empty() ? kDemoUser : user_, Role::Operator,
                                  env ? env : kDemoPassword);
    else
      actor = login(store);
    app::DemoIncidentOptions demo;
    demo.firstSeed = static_cast<std::uint32_t>(seed_);
    demo.width = width_;
    demo.height = height_;
    demo.camera = camera_;
    for (int i = 0; i < count_; ++i) {
      const NewIncident n = app::makeDemoIncident(i, demo);
      const std::int64_t id = store.insert(*actor, n);
      std::cout << nlohmann::json{{"committed", id}}.dump() << std::endl;  // flushed: the row is durable
    }
    return 0;
  }

  // A workstation with a spool: forwards what the spool holds when the server is there, logs
  // into the spool while it is not (and from the first failed insert on).
  int demoWithSpool() {
    checkInput(count_ >= 1 && count_ <= 100000, "--count must lie in 1..100000, got " + std::to_string(count_));
    checkInput(!user_.empty(), "--spool needs --user (the spool checks the server's users)");
    IncidentStore spool(spool_);
    std::unique_ptr<IncidentStore> server;
    std::optional<Actor> online, offline;
    auto goOffline = [&](const std::string& why) {
      server.reset();
      online.reset();
      std::cerr << "vigil-cli: offline, logging into the spool " << spool_ << ": " << why << std::endl;
      offline = login(spool);
    };
    try {
      server = std::make_unique<IncidentStore>(db_);
      online = login(*server);
      refreshSpoolUsers(*server, spool);
      forwardSpool(spool, *server, *online, [](std::int64_t from, std::int64_t to) {
        std::cout << nlohmann::json{{"forwarded", to}, {"spool_id", from}}.dump() << std::endl;
      });
    } catch (const StoreUnreachableError& e) {
      goOffline(e.what());
    }
    app::DemoIncidentOptions demo;
    demo.firstSeed = static_cast<std::uint32_t>(seed_);
    demo.width = width_;
    demo.height = height_;
    demo.camera = camera_;
    for (int i = 0; i < count_; ++i) {
      const NewIncident n = app::makeDemoIncident(i, demo);
      if (server) {
        try {
          std::cout << nlohmann::json{{"committed", server->insert(*online, n)}}.dump() << std::endl;
          continue;
        } catch (const StoreUnreachableError& e) {
          goOffline(e.what());
        }
      }
      std::cout << nlohmann::json{{"spooled", spool.insert(*offline, n)}}.dump() << std::endl;
    }
    return 0;
  }

  int list(IncidentStore& store, const Actor& actor) {
    IncidentFilter f;
    if (!since_.empty()) f.since = since_;
    if (!until_.empty()) f.until = until_;
    if (!filterCamera_.empty()) f.camera = filterCamera_;
    if (!verdict_.empty()) f.verdict = verdict_;
    checkInput(!(reviewed_ && !reviewState_.empty()), "give either --reviewed or --review, not both");
    if (reviewed_) f.review = ReviewState::Reviewed;
    if (!reviewState_.empty()) f.review = reviewStateFromString(reviewState_);
    if (!tag_.empty()) f.tag = tag_;
    checkInput(limit_ >= -1, "--limit must be >= 0");
    checkInput(offset_ >= 0, "--offset must be >= 0");
    f.limit = limit_;
    f.offset = offset_;
    const IncidentPage page = store.list(actor, f);
    if (json_) {
      nlohmann::json items = nlohmann::json::array();
      for (const IncidentSummary& s : page.incidents) items.push_back(summaryJson(s));
      printJsonSafe({{"total", page.total}, {"incidents", items}});
      return 0;
    }
    std::cout << page.total << " incident(s)\n";
    for (const IncidentSummary& s : page.incidents)
      std::cout << s.id << "  " << s.time << "  " << s.camera << "  " << s.verdict << " (" << s.confidence
                << ")  " << toString(s.review) << (s.hold ? "  HOLD" : "") << "  by " << s.operatorName << "\n";
    std::cout << std::flush;
    return 0;
  }

  int show(IncidentStore& store, const Actor& actor) {
    const Incident inc = store.get(actor, id_, false);
    nlohmann::json j = summaryJson(inc.summary);
    j["roi"] = {inc.roi.x, inc.roi.y, inc.roi.width, inc.roi.height};
    j["shape"] = inc.shape;
    j["distances"] = jsonOrText(inc.distancesJson);
    j["reason"] = inc.reason;
    j["notes"] = inc.notes;
    j["tags"] = inc.tags;
    j["clusters"] = jsonOrText(inc.clustersJson);
    j["vps"] = jsonOrText(inc.vpsJson);
    j["record_sha256"] = inc.recordSha256;
    nlohmann::json evidence = nlohmann::json::array();
    for (const EvidenceBlob& b : inc.evidence)
      evidence.push_back({{"name", b.name}, {"format", b.format}, {"width", b.width}, {"height", b.height},
                          {"sha256", b.sha256}});
    j["evidence"] = evidence;
    return done(j);
  }

  // The station key file: --station-key, or beside a --db file.
  std::string keyPath() const {
    checkInput(!stationKey_.empty() || (db_.rfind("postgresql://", 0) != 0 && db_.rfind("postgres://", 0) != 0),
               "--station-key FILE is needed for a log on a server");
    return stationKey_.empty() ? StationKey::pathForDatabase(db_) : stationKey_;
  }

  int showKeys() {
    const std::string path = keyPath();
    const std::optional<StationKey> current = StationKey::loadExisting(path);
    nlohmann::json retired = nlohmann::json::array();
    for (const RetiredStationKey& k : StationKey::retiredKeys(path))
      retired.push_back({{"fingerprint", k.fingerprint}, {"retired_utc", k.retiredUtc}, {"retired_by", k.retiredBy}});
    return done({{"station_key", current ? current->fingerprint() : std::string()}, {"retired", retired}});
  }

  int verify() {
    VerifyReport r = verifyFile(file_);
    // Which of the station's keys signed it, when a key or log was given to compare with.
    std::optional<KeyIdentity> signer;
    if (!r.stationKeyFingerprint.empty() && (!db_.empty() || !stationKey_.empty())) {
      signer = StationKey::identify(keyPath(), r.stationKeyFingerprint);
      if (signer->standing == KeyStanding::Unknown)
        r.problems.push_back("signed by a key that is not this station's (neither its current key nor a retired one)");
      if (signer->standing == KeyStanding::Retired && !r.exportedUtc.empty() && r.exportedUtc > signer->retiredUtc)
        r.problems.push_back("signed at " + r.exportedUtc + " by a key retired at " + signer->retiredUtc +
                             " (a retired key signs nothing new)");
    }
    const std::string standing = signer ? toString(signer->standing) : "unchecked";
    if (json_) {
      nlohmann::json j = {{"file", displayLocation(file_)}, {"kind", r.kind}, {"ok", r.ok()}, {"problems", r.problems},
                          {"incidents", r.incidents}, {"blobs", r.blobs}, {"audit_rows", r.auditRows},
                          {"station_key", r.stationKeyFingerprint}};
      if (!r.stationKeyFingerprint.empty()) {
        j["station_key_standing"] = standing;
        j["exported_utc"] = r.exportedUtc;
        if (signer && signer->standing == KeyStanding::Retired) j["station_key_retired_utc"] = signer->retiredUtc;
      }
      printJsonSafe(j);
    } else {
      std::cout << displayLocation(file_) << ": " << r.kind << ", " << r.incidents << " incident(s), " << r.blobs
                << " blob(s), " << r.auditRows << " audit row(s): " << (r.ok() ? "ok" : "MISMATCH") << "\n";
      if (!r.stationKeyFingerprint.empty()) {
        std::cout << "signed by station key " << r.stationKeyFingerprint;
        if (!signer)
          std::cout << " (not compared with a station's keys: give --db or --station-key)";
        else if (signer->standing == KeyStanding::Current)
          std::cout << " (this station's current key)";
        else if (signer->standing == KeyStanding::Retired)
          std::cout << " (a retired key of this station, retired " << signer->retiredUtc << " by "
                    << displayText(signer->retiredBy) << ")";
        else
          std::cout << " (not a key of this station)";
        std::cout << "\n";
      }
      for (const std::string& p : r.problems) std::cout << "  " << p << "\n";
      std::cout << std::flush;
    }
    return r.ok() ? 0 : 3;
  }

  int migrate() {
    MigrateReport r;
    try {
      r = migrateLog(file_, out_, [this](std::int64_t done, std::int64_t total) {
        if (!json_) std::cout << "copied " << done << " / " << total << " incidents" << std::endl;
      });
    } catch (const SchemaError& e) {
      // A log that does not verify (source or copy) is exit 3, as incidents verify.
      const std::string what = e.what();
      if (what.find("does not verify") == std::string::npos) throw;
      std::cerr << "vigil-cli: " << what << std::endl;
      return 3;
    }
    return done({{"from", r.from}, {"to", r.to}, {"incidents", r.incidents}, {"copied", r.incidentsCopied},
                 {"updated", r.incidentsUpdated}, {"already_there", r.incidentsSkipped},
                 {"audit_rows", r.auditRows}, {"audit_rows_copied", r.auditRowsCopied}, {"users", r.users},
                 {"audit_head", r.auditHead}, {"verified", true}});
  }

  CLI::App *migrate_ = nullptr, *demo_ = nullptr, *list_ = nullptr, *show_ = nullptr, *review_ = nullptr, *hold_ = nullptr,
           *note_ = nullptr, *export_ = nullptr, *verify_ = nullptr, *purge_ = nullptr, *users_ = nullptr,
           *usersAdd_ = nullptr, *usersPasswd_ = nullptr, *usersRole_ = nullptr, *usersList_ = nullptr,
           *key_ = nullptr, *keyShow_ = nullptr, *keyRotate_ = nullptr;
  std::string db_, user_, camera_ = "sim-station-1", since_, until_, filterCamera_, verdict_, reviewState_, tag_,
      text_, out_, pdf_, file_, name_, role_, cameras_, stationKey_, spool_;
  long long seed_ = 1;
  int count_ = 0, width_ = 320, height_ = 240, limit_ = -1, offset_ = 0;
  std::int64_t id_ = 0;
  double days_ = 31;
  bool json_ = false, reviewed_ = false, release_ = false, passwordStdin_ = false;
};

std::unique_ptr<Command> makeIncidentsCommand() { return std::make_unique<IncidentsCommand>(); }
const CommandRegistration kRegistered(makeIncidentsCommand);

}  // namespace
}  // namespace vigil::cli
