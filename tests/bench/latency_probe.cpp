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
#include "analysis/analysis_run.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "window/scene_overlays.h"
#include "workstation.h"
#include "qt_test_application.h"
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
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::heldItemFound, &window,
                   [&](const QRect& box) { item = box; });
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->hasSignal(); }, 60000));
  QMetaObject::invokeMethod(station.worker(), &vigil::gui::CaptureWorker::findHeldItem,
                            Qt::QueuedConnection);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !item.isNull(); }, 10000));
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

}  // namespace
