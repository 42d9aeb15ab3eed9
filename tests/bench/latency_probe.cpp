// Latency probe of the GUI thread (issue 8's numbers): the real window on the simulated
// station for VIGIL_PROBE_SECONDS (default 60) with live video, live normals in the held
// item's region, the zone watch, the VP and cluster overlays refreshed every few seconds,
// and two Illuminate & analyse runs started by clicking the toolbar button. A 5 ms precise
// QTimer on the GUI thread records the gap between its ticks: a gap longer than 5 ms is the
// time the GUI thread was busy. It prints the maximum and the 99th percentile of the gaps,
// and the click-to-verdict times. It is a measurement (tests/bench), not a test: the printed
// numbers are the result; it fails only when the run itself did not happen (no analysis, no
// maps), never on a time. VIGIL_PROBE_STATION=FILE runs it on that station file instead of
// the built-in three cameras.
// LatencyProbe.AnalysisAfterTheCapture (issue 13's speed number): VIGIL_PROBE_ANALYSES
// (default 20) Illuminate & analyse runs on the default station, each timed from the moment
// the capture worker received the last light frame to the verdict painted on screen; it
// prints the median and p95 of that and of each stage, and the engine's share. Run only it:
//   QT_QPA_PLATFORM=offscreen vigil_latency_probe --gtest_filter='*AnalysisAfterTheCapture'
#include "analysis/analysis_run.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "window/scene_overlays.h"
#include "workstation.h"
#include "qt_test_application.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/tools/roi_tool.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFont>
#include <QStyleFactory>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QToolBar>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {

using vigil::gui::MainWindow;

// The application, timing every event it delivers on the GUI thread: the slowest ones name
// what stalled it (receiver's class and object name, event type).
class TimedApplication : public QApplication {
 public:
  using QApplication::QApplication;
  struct Slow {
    double ms = 0;
    std::string what;
  };
  bool notify(QObject* receiver, QEvent* event) override {
    if (logging && QThread::currentThread() == thread()) return logged(receiver, event);
    if (!recording || QThread::currentThread() != thread()) return QApplication::notify(receiver, event);
    QElapsedTimer t;
    t.start();
    const double cpu0 = threadCpuMs();
    const int type = event->type();
    // Read before delivery: the event may delete the receiver (DeferredDelete).
    const char* className = receiver->metaObject()->className();
    const QString objectName = receiver->objectName();
    const bool result = QApplication::notify(receiver, event);
    const double ms = t.nsecsElapsed() / 1e6;
    if (ms >= 15.0) {
      cpuOfSlow += threadCpuMs() - cpu0;
      wallOfSlow += ms;
      std::string what = std::string(className) + " '" + objectName.toStdString() + "' event " +
                         std::to_string(type);
      Slow& s = slowest[what];
      s.what = what;
      s.ms = std::max(s.ms, ms);
      ++counts[what];
    }
    return result;
  }
  // The GUI thread's own CPU time: a slow event that used little of it waited (for the
  // CPU, taken by other threads or processes, or for a lock), it did not compute.
  static double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
  }
  // Every outermost event the GUI thread delivers while `logging`: when, how long, what.
  struct Logged {
    std::chrono::steady_clock::time_point start, end;
    double cpuMs = 0;
    std::string what;
  };
  bool logged(QObject* receiver, QEvent* event) {
    if (depth_++ > 0) {
      const bool result = QApplication::notify(receiver, event);
      --depth_;
      return result;
    }
    Logged l;
    l.what = std::string(receiver->metaObject()->className()) + " event " + std::to_string(event->type());
    const double cpu0 = threadCpuMs();
    l.start = std::chrono::steady_clock::now();
    const bool result = QApplication::notify(receiver, event);
    l.end = std::chrono::steady_clock::now();
    l.cpuMs = threadCpuMs() - cpu0;
    --depth_;
    log.push_back(std::move(l));
    return result;
  }
  bool logging = false;
  std::vector<Logged> log;
  int depth_ = 0;
  bool recording = false;
  double cpuOfSlow = 0, wallOfSlow = 0;
  std::map<std::string, Slow> slowest;
  std::map<std::string, int> counts;
};

TimedApplication& timedApplication() {
  static int argc = 1;
  static char name[] = "vigil-latency-probe";
  static char* argv[] = {name, nullptr};
  // As vigil::test::ensureApplication() (which then finds this one), never destroyed.
  static auto* app = [] {
    auto* a = new TimedApplication(argc, argv);
    QApplication::setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(12);
    QApplication::setFont(font);
    return a;
  }();
  return *app;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  return v[k];
}

// Shows the window, starts the station and waits for its first picture, then asks the
// simulator where the held item is (both probes analyse that item).
void showAndFindHeldItem(MainWindow& window, vigil::gui::LiveStation& station, QRect& item) {
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::heldItemFound, &window,
                   [&item](const QRect& box) { item = box; });
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->hasSignal(); }, 60000));
  QMetaObject::invokeMethod(station.worker(), &vigil::gui::CaptureWorker::findHeldItem, Qt::QueuedConnection);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !item.isNull(); }, 10000));
}

TEST(LatencyProbe, GuiThreadStallsWithLiveVideoMapsAndTwoAnalyses) {
  TimedApplication& app = timedApplication();
  vigil::test::ensureApplication();
  const char* env = std::getenv("VIGIL_PROBE_SECONDS");
  const int seconds = env ? std::max(15, std::atoi(env)) : 60;

  MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.resize(1600, 1000);
  // VIGIL_PROBE_STATION=FILE: a station file of its own (e.g. sixteen cameras, simulated and
  // RTSP mixed); the first camera is live.
  const char* stationFile = std::getenv("VIGIL_PROBE_STATION");
  vigil::gui::LiveStation station{stationFile && *stationFile
                                      ? vigil::hw::loadStationConfig(stationFile)
                                      : vigil::hw::simulatedStation({"station", 1, 3, 640, 480, 15.0, false})};
  vigil::gui::AnalysisRun analysis(station.worker());
  vigil::gui::connectWorkstation(window, station, analysis);
  QRect item;
  showAndFindHeldItem(window, station, item);
  if (::testing::Test::HasFatalFailure()) return;
  ASSERT_FALSE(item.isEmpty());
  // A region of a size an operator draws around a held item (at least 48 px a side).
  QRect region = item.adjusted(-8, -8, 8, 8);
  if (region.width() < 48) region.adjust(-(48 - region.width()) / 2, 0, (48 - region.width() + 1) / 2, 0);
  if (region.height() < 48) region.adjust(0, -(48 - region.height()) / 2, 0, (48 - region.height() + 1) / 2);
  window.roiTool()->setRoi(region & QRect(0, 0, 640, 480));
  window.sceneOverlays()->vanishingPointsAction()->setChecked(true);
  window.sceneOverlays()->clustersAction()->setChecked(true);
  auto* toolBar = window.findChild<QToolBar*>(QStringLiteral("operatorToolBar"));
  ASSERT_NE(toolBar, nullptr);
  QWidget* analyseButton = toolBar->widgetForAction(window.analyseAction());
  ASSERT_NE(analyseButton, nullptr);

  // The probe.
  std::vector<double> gapsMs;
  gapsMs.reserve(static_cast<std::size_t>(seconds) * 250);
  QElapsedTimer clock;
  clock.start();
  qint64 last = clock.nsecsElapsed();
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(5);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    gapsMs.push_back((now - last) / 1e6);
    last = now;
  });

  // Two analyses, clicked at a third and two thirds of the run.
  std::vector<double> clickToVerdictMs;
  qint64 clickedAt = -1;
  int succeeded = 0;
  QObject::connect(&window, &MainWindow::analysisShown, &window, [&](bool ok) {
    if (clickedAt >= 0) clickToVerdictMs.push_back((clock.nsecsElapsed() - clickedAt) / 1e6);
    clickedAt = -1;
    succeeded += ok ? 1 : 0;
  });
  auto click = [&] {
    if (!window.analyseAction()->isEnabled()) return;
    clickedAt = clock.nsecsElapsed();
    QTest::mouseClick(analyseButton, Qt::LeftButton);
  };
  QTimer::singleShot(seconds * 1000 / 3, &window, click);
  QTimer::singleShot(seconds * 2000 / 3, &window, click);

  const quint64 framesBefore = window.cameraView()->framesShown();
  const quint64 mapsBefore = window.liveMapsShown();
  // The real event loop (not a processEvents() polling loop, which adds its own sleeps).
  QEventLoop loop;
  QTimer::singleShot(seconds * 1000, &loop, &QEventLoop::quit);
  probe.start();
  last = clock.nsecsElapsed();
  app.recording = true;
  const double guiCpu0 = TimedApplication::threadCpuMs();
  loop.exec();
  const double guiCpuMs = TimedApplication::threadCpuMs() - guiCpu0;
  app.recording = false;
  probe.stop();
  const double elapsed = clock.nsecsElapsed() / 1e9;
  const double fps = (window.cameraView()->framesShown() - framesBefore) / elapsed;
  const double mapsPerSecond = (window.liveMapsShown() - mapsBefore) / elapsed;
  station.stop();

  const double maxGap = gapsMs.empty() ? 0 : *std::max_element(gapsMs.begin(), gapsMs.end());
  const double p99 = percentile(gapsMs, 0.99);
  const long over50 = std::count_if(gapsMs.begin(), gapsMs.end(), [](double g) { return g > 50.0; });
  std::printf("latency probe: %d s, %zu ticks of 5 ms; gap max %.1f ms, p99 %.1f ms, p50 %.1f ms, "
              "gaps > 50 ms: %ld\n",
              seconds, gapsMs.size(), maxGap, p99, percentile(gapsMs, 0.5), over50);
  std::printf("latency probe: shown %.1f frames/s, %.1f live maps/s; zone alarms %llu; "
              "VP results %llu, cluster results %llu\n",
              fps, mapsPerSecond, static_cast<unsigned long long>(window.sceneOverlays()->alarmsShown()),
              static_cast<unsigned long long>(window.sceneOverlays()->vpResultsShown()),
              static_cast<unsigned long long>(window.sceneOverlays()->clusterResultsShown()));
  for (double ms : clickToVerdictMs) std::printf("latency probe: click to verdict %.0f ms\n", ms);
  std::string load;
  std::getline(std::ifstream("/proc/loadavg"), load);
  std::printf("latency probe: slow events (>= 15 ms) took %.0f ms of wall time, %.0f ms of the GUI "
              "thread's CPU; the GUI thread used %.0f %% of a core; load average %s\n",
              app.wallOfSlow, app.cpuOfSlow, 100.0 * guiCpuMs / (elapsed * 1000.0), load.c_str());
  std::vector<TimedApplication::Slow> slow;
  for (const auto& [what, s] : app.slowest) slow.push_back(s);
  std::sort(slow.begin(), slow.end(), [](const auto& a, const auto& b) { return a.ms > b.ms; });
  for (std::size_t i = 0; i < slow.size() && i < 12; ++i)
    std::printf("latency probe: slow event %.1f ms (%d times >= 15 ms): %s\n", slow[i].ms,
                app.counts[slow[i].what], slow[i].what.c_str());
  std::fflush(stdout);

  EXPECT_EQ(succeeded, 2);
  EXPECT_EQ(clickToVerdictMs.size(), 2u);
  EXPECT_GT(gapsMs.size(), static_cast<std::size_t>(seconds) * 20) << "the probe barely ran";
  EXPECT_GT(window.liveMapsShown(), 0u);
}

// The time between the engine's stage announcements in analyseRegion.
class StageTimes : public vigil::Progress {
 public:
  void report(double, const std::string& step) override {
    const auto now = std::chrono::steady_clock::now();
    if (!current_.empty()) ms[current_] += std::chrono::duration<double, std::milli>(now - since_).count();
    current_ = step;
    since_ = now;
  }
  std::map<std::string, double> ms;

 private:
  std::string current_;
  std::chrono::steady_clock::time_point since_;
};

double msBetween(vigil::hw::Clock::time_point a, vigil::hw::Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

TEST(LatencyProbe, AnalysisAfterTheCapture) {
  TimedApplication& app = timedApplication();
  vigil::test::ensureApplication();
  const char* env = std::getenv("VIGIL_PROBE_ANALYSES");
  const int runs = std::clamp(env ? std::atoi(env) : 20, 3, 500);

  MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.resize(1600, 1000);
  // The default station: what `vigil` opens without a station file (three simulated
  // platforms, commissioned from their own pictures).
  vigil::gui::LiveStation station{vigil::hw::simulatedStation({})};
  vigil::gui::AnalysisRun analysis(station.worker());
  // Stamped before the window shows the result (connected before the workstation's wiring)...
  vigil::hw::Clock::time_point resultArrived;
  double resultArrivedCpu = 0;
  QObject::connect(&analysis, &vigil::gui::AnalysisRun::finished, &window, [&] {
    resultArrived = vigil::hw::Clock::now();
    resultArrivedCpu = TimedApplication::threadCpuMs();
  });
  // The capture handed to the solve: AnalysisRun says so once it started the solve (stamped
  // before the window shows that progress).
  vigil::hw::Clock::time_point captureArrived;
  const QString solving = vigil::gui::AnalysisRun::tr("Computing the normals…");
  QObject::connect(&analysis, &vigil::gui::AnalysisRun::progress, &window, [&](double, const QString& text) {
    if (text == solving) captureArrived = vigil::hw::Clock::now();
  });
  vigil::gui::connectWorkstation(window, station, analysis);
  // ... and after (the capture handed to the solve; the widgets set, then painted).
  struct Run {
    double toSolve, solve, solveToGui, show, paint, total;
    double showCpu, paintCpu;  // the GUI thread's CPU time
    vigil::hw::Clock::time_point from, to;
  };
  std::vector<Run> done;
  std::vector<vigil::gui::AnalysisResult> results;
  int failures = 0;
  QObject::connect(&analysis, &vigil::gui::AnalysisRun::finished, &window,
                   [&](const vigil::gui::AnalysisResult& r) {
                     const vigil::hw::Clock::time_point shown = vigil::hw::Clock::now();
                     const double shownCpu = TimedApplication::threadCpuMs();
                     // On screen: laid out (the geometry changes post their layout pass),
                     // then painted.
                     QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
                     QCoreApplication::sendPostedEvents(nullptr, QEvent::UpdateRequest);
                     const vigil::hw::Clock::time_point painted = vigil::hw::Clock::now();
                     const double paintedCpu = TimedApplication::threadCpuMs();
                     const vigil::hw::Clock::time_point last = r.capture.lastFrameAt;
                     done.push_back({msBetween(last, captureArrived), r.solveMs,
                                     msBetween(captureArrived, resultArrived) - r.solveMs,
                                     msBetween(resultArrived, shown), msBetween(shown, painted),
                                     msBetween(last, painted), shownCpu - resultArrivedCpu, paintedCpu - shownCpu,
                                     last, painted});
                     results.push_back(r);
                   });
  // A capture that fails (a light not seen in its frame on a loaded machine) is no analysis:
  // it is counted and said, and another run takes its place (up to `runs` more).
  QObject::connect(&analysis, &vigil::gui::AnalysisRun::failed, &window, [&](const QString& message, bool) {
    ++failures;
    std::printf("analysis after the capture: a run failed: %s\n", qPrintable(message));
  });
  QRect item;
  showAndFindHeldItem(window, station, item);
  if (::testing::Test::HasFatalFailure()) return;
  ASSERT_FALSE(item.isEmpty());
  // The demo's rectangle: the item with a fifth of its size around it.
  const cv::Rect r = vigil::operatorRectangle(cv::Rect(item.x(), item.y(), item.width(), item.height()),
                                              cv::Size(640, 480));
  window.roiTool()->setRoi(QRect(r.x, r.y, r.width, r.height));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.analyseAction()->isEnabled(); }, 10000));

  app.log.clear();
  app.logging = true;
  while (static_cast<int>(done.size()) < runs && failures < runs) {
    const std::size_t before = done.size() + static_cast<std::size_t>(failures);
    window.analyseAction()->trigger();
    ASSERT_TRUE(vigil::test::waitUntil(
        [&] { return done.size() + static_cast<std::size_t>(failures) > before; }, 30000));
    // The next one once the window is idle again (as an operator would click).
    ASSERT_TRUE(vigil::test::waitUntil([&] { return window.analyseAction()->isEnabled(); }, 10000));
  }
  app.logging = false;
  station.stop();
  ASSERT_EQ(done.size(), static_cast<std::size_t>(runs)) << failures << " runs failed";
  // What the GUI thread did between each run's last light frame and its verdict painted.
  struct Spent {
    double wall = 0, cpu = 0;
  };
  std::map<std::string, Spent> spent;
  double guiBusy = 0, guiCpu = 0;
  for (const Run& run : done)
    for (const TimedApplication::Logged& e : app.log) {
      const auto from = std::max(e.start, run.from), to = std::min(e.end, run.to);
      if (to <= from) continue;
      const double wall = msBetween(from, to), whole = msBetween(e.start, e.end);
      const double cpu = whole > 0 ? e.cpuMs * wall / whole : 0;
      spent[e.what].wall += wall / runs;
      spent[e.what].cpu += cpu / runs;
      guiBusy += wall / runs;
      guiCpu += cpu / runs;
    }

  // The engine's stages, timed again on the same captures (outside the window's run).
  std::map<std::string, std::vector<double>> stages;
  int sameVerdict = 0;
  QString treeProblem;
  const std::shared_ptr<const vigil::ObjectClassifier> tree = vigil::gui::loadObjectTree(&treeProblem);
  for (const vigil::gui::AnalysisResult& res : results) {
    vigil::RegionAnalysisOptions o = res.capture.analysisOptions();
    o.geometry = res.analysis->geometry;
    o.metresPerPixel = res.analysis->metresPerPixel;
    if (o.metresPerPixel > 0 && res.capture.focalPx > 0)
      o.photometric.nearDistance = o.metresPerPixel * res.capture.focalPx;
    o.classifier = tree.get();
    StageTimes times;
    const cv::Rect roi(res.roi.x(), res.roi.y(), res.roi.width(), res.roi.height());
    const vigil::RegionAnalysis again = vigil::analyseRegion(res.capture.lightCapture(o.geometry), roi, o, times);
    times.report(1.0, "");
    sameVerdict += again.verdict.label == res.analysis->verdict.label ? 1 : 0;
    for (const auto& [step, ms] : times.ms) stages[step].push_back(ms);
  }

  auto column = [&](double Run::*field) {
    std::vector<double> v;
    for (const Run& run : done) v.push_back(run.*field);
    return v;
  };
  auto line = [&](const char* what, const std::vector<double>& v) {
    std::printf("analysis after the capture: %-44s median %6.1f ms, p95 %6.1f ms\n", what, percentile(v, 0.5),
                percentile(v, 0.95));
  };
  std::printf("analysis after the capture: %d runs on the default station (%d failed captures), region %d x %d; "
              "verdict %s\n",
              runs, failures, r.width, r.height, vigil::toString(results.back().analysis->verdict.label));
  line("last light frame -> verdict painted (total)", column(&Run::total));
  line("last light frame -> capture handed to the solve", column(&Run::toSolve));
  line("solve (analyseRegion on the worker)", column(&Run::solve));
  line("to the pool and back (total - solve - rest)", column(&Run::solveToGui));
  line("result shown (widgets set)", column(&Run::show));
  line("painted", column(&Run::paint));
  line("result shown: the GUI thread's CPU", column(&Run::showCpu));
  line("painted: the GUI thread's CPU", column(&Run::paintCpu));
  std::printf("analysis after the capture: the GUI thread in that time, per run: busy %.1f ms (CPU %.1f ms) in "
              "events:\n",
              guiBusy, guiCpu);
  std::vector<std::pair<std::string, Spent>> byWall(spent.begin(), spent.end());
  std::sort(byWall.begin(), byWall.end(), [](const auto& a, const auto& b) { return a.second.wall > b.second.wall; });
  for (std::size_t i = 0; i < byWall.size() && i < 8; ++i)
    std::printf("analysis after the capture:   %6.1f ms (CPU %5.1f ms) %s\n", byWall[i].second.wall,
                byWall[i].second.cpu, byWall[i].first.c_str());
  for (const auto& [step, ms] : stages) line(("engine stage: " + step).c_str(), ms);
  std::printf("analysis after the capture: the engine's stages timed again on the same captures "
              "(%d of %d with the same verdict)\n",
              sameVerdict, runs);
  std::string load;
  std::getline(std::ifstream("/proc/loadavg"), load);
  std::printf("analysis after the capture: load average %s\n", load.c_str());
  std::fflush(stdout);
  EXPECT_EQ(sameVerdict, runs);
}

}  // namespace
