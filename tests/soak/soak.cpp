// vigil_soak: the workstation run for a long time (issue 19's soak; tests/soak/run_soak.sh
// runs it and plots what it records). The real window on the built-in three-camera simulated
// station, logged in as a supervisor of a fresh incident log, with:
//   - Illuminate & analyse clicked every 10 s (on the live camera's held item);
//   - every sixth analysis (once a minute) raised as an incident;
//   - the live camera switched every 5 minutes (round the three);
//   - the review window open, refreshed after each incident and every 10 s, showing the
//     newest incident (its frames and maps loaded).
// Every 10 s it appends a sample to samples.csv: resident memory, open file descriptors,
// threads, the GUI thread's longest stall in the last 10 s (a 5 ms precise timer's longest
// gap), frames shown per second, analyses and incidents so far, and the load average (the
// machine may be shared: stalls and frame rates then are not an idle machine's). At the end
// it verifies the incident log (hashes, audit chain) and that every raised incident is in
// it, and writes summary.json. Exit 0 when the run happened and the log verified, 1 if not;
// the figures themselves are judged by run_soak.sh, not here.
//   vigil_soak --minutes N --out DIR
#include "analysis/analysis_run.h"
#include "analysis/incident_recorder.h"
#include "incident_table_model.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "review_window.h"
#include "workstation.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/tools/roi_tool.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFont>
#include <QStyleFactory>
#include <QThreadPool>
#include <QTimer>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

namespace {

using vigil::gui::MainWindow;

long statusField(const char* key) {  // from /proc/self/status, e.g. "VmRSS" (kB), "Threads"
  std::ifstream in("/proc/self/status");
  const std::string prefix = std::string(key) + ":";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return std::atol(line.c_str() + prefix.size());
  return -1;
}

long openFds() {
  long n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
  return n - 1;  // the directory_iterator's own descriptor
}

double loadAverage() {
  double load = 0;
  std::ifstream("/proc/loadavg") >> load;
  return load;
}

// The operator's region around the held item (at least 48 px a side), as the probe draws it.
QRect regionAround(const QRect& item, const QSize& image) {
  QRect r = item.adjusted(-8, -8, 8, 8);
  if (r.width() < 48) r.adjust(-(48 - r.width()) / 2, 0, (48 - r.width() + 1) / 2, 0);
  if (r.height() < 48) r.adjust(0, -(48 - r.height()) / 2, 0, (48 - r.height() + 1) / 2);
  return r & QRect(QPoint(0, 0), image);
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
  QFont font(QStringLiteral("DejaVu Sans"));
  font.setPixelSize(12);
  QApplication::setFont(font);
  double minutes = 60;
  QString outDir = QStringLiteral("soak-out");
  const QStringList args = QApplication::arguments();
  for (int i = 1; i + 1 < args.size(); ++i) {
    if (args[i] == QLatin1String("--minutes")) minutes = args[i + 1].toDouble();
    if (args[i] == QLatin1String("--out")) outDir = args[i + 1];
  }
  if (!(minutes >= 1 && minutes <= 24 * 60)) {
    std::fprintf(stderr, "vigil_soak: --minutes must lie in 1 .. 1440\n");
    return 2;
  }
  QDir().mkpath(outDir);
  // The run's own settings, data and incident log (never the user's).
  QCoreApplication::setOrganizationName(QStringLiteral("VigilSoak"));
  qputenv("XDG_CONFIG_HOME", QDir(outDir).absoluteFilePath(QStringLiteral("config")).toUtf8());
  const std::string logPath = QDir(outDir).absoluteFilePath(QStringLiteral("incidents.sqlite")).toStdString();
  for (const char* side : {"", "-wal", "-shm"}) std::filesystem::remove(logPath + side);

  auto store = std::make_shared<vigil::incidents::IncidentStore>(logPath);
  const std::string password = "soak supervisor password";
  const vigil::incidents::Actor admin =
      store->bootstrapUser("soak-admin", vigil::incidents::Role::Admin, "soak admin password");
  store->addUser(admin, "soak", vigil::incidents::Role::Supervisor, password);
  const vigil::incidents::Actor supervisor = store->login("soak", password);

  MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.resize(1600, 1000);
  vigil::gui::LiveStation station{vigil::hw::simulatedStation({"station", 1, 3, 640, 480, 15.0, false})};
  vigil::gui::AnalysisRun analysis(station.worker());
  vigil::gui::connectWorkstation(window, station, analysis);
  vigil::gui::IncidentRecorder recorder;
  vigil::gui::connectIncidents(window, recorder);
  recorder.setSession(store, supervisor);
  vigil::gui::ReviewWindow review(store, supervisor, recorder.storeThread());
  review.resize(1400, 900);

  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::heldItemFound, &window, [&](const QRect& box) {
    if (!box.isEmpty()) window.roiTool()->setRoi(regionAround(box, QSize(640, 480)));
  });
  auto findItem = [&] {
    QMetaObject::invokeMethod(station.worker(), &vigil::gui::CaptureWorker::findHeldItem, Qt::QueuedConnection);
  };

  // The review: refreshed, then the newest incident shown.
  vigil::gui::IncidentTableModel* model = review.model();
  qint64 newestRaised = 0;
  QObject::connect(model, &vigil::gui::IncidentTableModel::pageLoaded, &review, [&](int) {
    if (newestRaised > 0) {
      const int row = model->rowOf(newestRaised);
      if (row >= 0) review.selectRow(row);
    }
  });

  int analyses = 0, analysesOk = 0, raiseFailures = 0, switches = 0, reviewShown = 0;
  std::set<qint64> raised;
  bool raiseNext = false;
  QObject::connect(&review, &vigil::gui::ReviewWindow::incidentShown, &review, [&](qint64) { ++reviewShown; });
  QObject::connect(&recorder, &vigil::gui::IncidentRecorder::raised, &window, [&](qint64 id) {
    raised.insert(id);
    newestRaised = std::max(newestRaised, id);
    model->refresh();
  });
  QObject::connect(&recorder, &vigil::gui::IncidentRecorder::failed, &window, [&](const QString& why) {
    ++raiseFailures;
    std::fprintf(stderr, "vigil_soak: raising failed: %s\n", why.toUtf8().constData());
  });
  QObject::connect(&window, &MainWindow::analysisShown, &window, [&](bool ok) {
    ++analyses;
    analysesOk += ok ? 1 : 0;
    if (ok && raiseNext && window.raiseIncidentAction()->isEnabled()) window.raiseIncidentAction()->trigger();
    raiseNext = false;
  });

  window.show();
  review.show();
  station.start();
  QElapsedTimer clock;
  clock.start();
  while (!window.cameraView()->hasSignal() && clock.elapsed() < 60000) QApplication::processEvents(QEventLoop::AllEvents, 50);
  if (!window.cameraView()->hasSignal()) {
    std::fprintf(stderr, "vigil_soak: the camera showed no picture within 60 s\n");
    return 1;
  }
  findItem();

  // The stall probe: the longest gap between 5 ms ticks since the last sample.
  double windowMaxGap = 0, runMaxGap = 0;
  qint64 lastTick = clock.nsecsElapsed();
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(5);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    windowMaxGap = std::max(windowMaxGap, (now - lastTick) / 1e6);
    lastTick = now;
  });

  // Analysis every 10 s; each sixth one raised; a switch every 5 min; review refreshed.
  int tick = 0;
  QTimer every10s;
  every10s.setInterval(10000);
  QObject::connect(&every10s, &QTimer::timeout, [&] {
    ++tick;
    if (tick % 30 == 0) {
      ++switches;
      window.requestCamera(switches % vigil::gui::LiveStation::kCameras);
      QTimer::singleShot(3000, &window, findItem);  // the new camera's item, once it shows
      return;
    }
    model->refresh();
    if (window.analyseAction()->isEnabled()) {
      raiseNext = tick % 6 == 0;
      window.analyseAction()->trigger();
    }
  });

  std::ofstream csv(QDir(outDir).absoluteFilePath(QStringLiteral("samples.csv")).toStdString());
  csv << "t_s,rss_kb,fds,threads,max_stall_ms,fps,analyses,incidents,load1\n";
  quint64 framesAtSample = 0;
  qint64 sampleAt = 0, startNs = 0;
  QTimer sampler;
  sampler.setInterval(10000);
  QObject::connect(&sampler, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    const quint64 frames = window.cameraView()->framesShown();
    const double fps = (frames - framesAtSample) / ((now - sampleAt) / 1e9);
    framesAtSample = frames;
    sampleAt = now;
    runMaxGap = std::max(runMaxGap, windowMaxGap);
    char row[256];
    std::snprintf(row, sizeof row, "%.1f,%ld,%ld,%ld,%.1f,%.2f,%d,%zu,%.2f\n", (now - startNs) / 1e9,
                  statusField("VmRSS"), openFds(), statusField("Threads"), windowMaxGap, fps, analyses, raised.size(),
                  loadAverage());
    csv << row << std::flush;
    windowMaxGap = 0;
  });

  startNs = sampleAt = clock.nsecsElapsed();
  framesAtSample = window.cameraView()->framesShown();
  QTimer::singleShot(static_cast<int>(minutes * 60000), &app, &QApplication::quit);
  lastTick = clock.nsecsElapsed();
  probe.start();
  every10s.start();
  sampler.start();
  app.exec();
  probe.stop();
  every10s.stop();
  sampler.stop();
  const double ranS = (clock.nsecsElapsed() - startNs) / 1e9;
  station.stop();
  recorder.storeThread()->waitForDone();

  // The incident log at the end: every hash and the audit chain, and every raised incident.
  vigil::incidents::IncidentStore check(logPath);
  const vigil::incidents::VerifyReport report = check.verify();
  const vigil::incidents::Actor reader = check.login("soak", password);
  std::size_t found = 0;
  for (qint64 id : raised) {
    try {
      if (check.get(reader, id, false).summary.id == id) ++found;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vigil_soak: incident %lld is missing: %s\n", static_cast<long long>(id), e.what());
    }
  }
  nlohmann::json summary = {{"minutes", ranS / 60.0},
                            {"analyses", analyses},
                            {"analyses_ok", analysesOk},
                            {"incidents_raised", raised.size()},
                            {"incidents_found", found},
                            {"raise_failures", raiseFailures},
                            {"camera_switches", switches},
                            {"review_incidents_shown", reviewShown},
                            {"log_incidents", report.incidents},
                            {"log_ok", report.ok()},
                            {"log_problems", report.problems},
                            {"max_stall_ms", runMaxGap}};
  std::ofstream(QDir(outDir).absoluteFilePath(QStringLiteral("summary.json")).toStdString()) << summary.dump(2) << "\n";
  std::cout << summary.dump(2) << std::endl;
  const bool ran = analysesOk > 0 && !raised.empty();
  return ran && report.ok() && found == raised.size() ? 0 : 1;
}
