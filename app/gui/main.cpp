// vigil: the operator workstation. The composition root: parses the options, builds the
// main window and the capture thread, connects them, and tears down in order (worker
// stopped, thread joined, lights off). Exit codes: 0 success, 1 the camera gave nothing (or
// failed), 2 bad options, a screenshot file that cannot be written or no writable data folder.

#include "analysis/analysis_run.h"
#include "command_line.h"
#include "commissioning_demo.h"
#include "commissioning_route.h"
#include "analysis/incident_recorder.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "quit_on_signal.h"
#include "review_demo.h"
#include "review_scripted.h"
#include "screenshot_run.h"
#include "window/text_size.h"
#include "session_controller.h"
#include "startup_checks.h"
#include "station_choice.h"
#include "station_document.h"
#include "open_station.h"
#include "translations.h"
#include "workstation.h"
#include "vigil/core/version.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/common/dark_theme.h"

#include <QApplication>
#include <QDateTime>
#include <QIcon>
#include <QSettings>
#include <QStringList>

#include <sys/stat.h>

#include <cstdio>
#include <memory>

namespace {

void printLine(std::FILE* stream, const QString& text) {
  std::fprintf(stream, "%s\n", text.toLocal8Bit().constData());
  std::fflush(stream);
}

int badUsage(const QString& message) {
  QString line = message.simplified();
  printLine(stderr, QStringLiteral("vigil: ") + line);
  return 2;
}

void setApplicationNames() {
  QCoreApplication::setOrganizationName(QStringLiteral("Vigil"));
  QCoreApplication::setApplicationName(QStringLiteral("vigil"));
  QCoreApplication::setApplicationVersion(QString::fromLatin1(vigil::versionString()));
}

// The time of a scripted run's events on stdout (UTC, ms): another process compares them.
QString nowUtc() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs); }

QString languageOf(const vigil::gui::LaunchOptions& options) {
  return options.language.isEmpty() ? vigil::gui::CommandLine::systemLanguage() : options.language;
}

}  // namespace

int main(int argc, char** argv) {
  using vigil::gui::CommandLine;
  // Everything the station writes (settings, logs, data folders, screenshots) is for the
  // station's account alone; the incident log, evidence and reports also set 600 themselves.
  ::umask(0077);

  QStringList arguments;
  for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);

  // First pass without any application object: --version, --help and bad options need no
  // display.
  CommandLine first;
  const CommandLine::Action action = first.parse(arguments);
  if (action == CommandLine::Action::Version) {
    printLine(stdout, QStringLiteral("vigil ") + QString::fromLatin1(vigil::versionString()));
    return 0;
  }
  if (action == CommandLine::Action::Help ||
      (action == CommandLine::Action::Error && !first.unknownOptionsAreQtOptions())) {
    QCoreApplication app(argc, argv);
    setApplicationNames();
    // The language option may be the bad one: fall back on the system's language.
    vigil::gui::installTranslations(app, languageOf(first.options()));
    CommandLine translated;  // option descriptions in the chosen language
    if (translated.parse(arguments) == CommandLine::Action::Help)
      translated.showHelpAndExit(arguments);
    return badUsage(translated.errorText());
  }

  // The GUI. QApplication takes its own options (-platform, -style...) out of argv.
  QApplication app(argc, argv);
  setApplicationNames();
  QApplication::setApplicationDisplayName(QStringLiteral("Vigil"));
  // The installed desktop entry and icon (packaging/desktop): window and task bar match them.
  QGuiApplication::setDesktopFileName(QStringLiteral("org.vigilproject.Vigil"));
  QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("org.vigilproject.Vigil")));
  {
    // Once untranslated to learn the language, then again for translated messages.
    CommandLine probe;
    probe.parse(QCoreApplication::arguments());
    vigil::gui::installTranslations(app, languageOf(probe.options()));
  }
  CommandLine commandLine;
  switch (commandLine.parse(QCoreApplication::arguments())) {
    case CommandLine::Action::Run:
      break;
    case CommandLine::Action::Version:
      printLine(stdout, QStringLiteral("vigil ") + QString::fromLatin1(vigil::versionString()));
      return 0;
    case CommandLine::Action::Help:
      commandLine.showHelpAndExit(QCoreApplication::arguments());
    case CommandLine::Action::Error:
      return badUsage(commandLine.errorText());
  }
  const vigil::gui::LaunchOptions options = commandLine.options();
  vigil::widgets::applyDarkTheme(app);
  // Before anything reads the settings (the text size does): a corrupt file is set aside.
  const QString settingsNote = vigil::gui::StartupChecks::setAsideCorruptSettings();
  if (!settingsNote.isEmpty())
    vigil::gui::StartupChecks::tell(settingsNote, options.screenshotPath.isEmpty(), false);
  vigil::gui::TextSize::applySaved();  // before any window: headline sizes follow the font

  const bool screenshotRun = !options.screenshotPath.isEmpty();
  if (screenshotRun) {
    const QString problem = vigil::gui::ScreenshotRun::checkTarget(options.screenshotPath);
    if (!problem.isEmpty()) return badUsage(problem);
  }

  const QString password = qEnvironmentVariable("VIGIL_PASSWORD");
  // The review screen of the station's own log, logged in as --user (a scripted run).
  if (options.view == QLatin1String("review") && !options.user.isEmpty())
    return vigil::gui::runReviewScripted(vigil::gui::IncidentRecorder::databasePath(), options.user, password,
                                         options.screenshotPath, options.timeoutSeconds, options.waitNew);
  // The supervisor's review screen on demo incidents: no camera needed. A screenshot run
  // has nobody to log in, so without --demo (or --user) it has no review screen to show.
  if (options.view == QLatin1String("review") && screenshotRun && !options.demo)
    return badUsage(QCoreApplication::translate("main", "--view review with --screenshot needs --demo "
                                                        "(a scripted run has nobody to log in)"));
  // The technician's commissioning screen on a rendered station picture.
  if (options.view == QLatin1String("commissioning") && screenshotRun && !options.demo)
    return badUsage(QCoreApplication::translate("main", "--view commissioning with --screenshot needs --demo "
                                                        "(a scripted run has nobody to log in)"));
  if (options.view == QLatin1String("commissioning") && options.demo)
    return vigil::gui::runCommissioningDemo(options.screenshotPath, options.timeoutSeconds);
  if (options.view == QLatin1String("review") && options.demo)
    return vigil::gui::runReviewDemo(options.screenshotPath, options.timeoutSeconds);
  // The admin's users window on the demo users.
  if (options.view == QLatin1String("users") && screenshotRun && !options.demo)
    return badUsage(QCoreApplication::translate("main", "--view users with --screenshot needs --demo "
                                                        "(a scripted run has nobody to log in)"));
  if (options.view == QLatin1String("users") && options.demo)
    return vigil::gui::runUsersDemo(options.screenshotPath, options.timeoutSeconds);

  // The incident log, zones and commissioning logs live in the data folder: without a
  // writable one nothing could be kept, so the workstation says so and does not start.
  const QString dataProblem = vigil::gui::StartupChecks::dataFolderProblem();
  if (!dataProblem.isEmpty()) {
    vigil::gui::StartupChecks::tell(dataProblem, !screenshotRun, true);
    return 2;
  }

  // The station: --station FILE, else the last one opened, else the built-in simulated one.
  vigil::gui::StationChoice stationChoice;
  try {
    vigil::gui::StationRequest request;
    request.file = options.stationFile;
    request.scene = options.scene;
    request.seed = options.seed;
    request.cameras = vigil::gui::LiveStation::kCameras;
    stationChoice = vigil::gui::chooseStation(request);
  } catch (const std::exception& e) {
    // A station file that cannot be used is named and refused; it is never overwritten.
    printLine(stderr, QStringLiteral("vigil: ") + QString::fromStdString(e.what()));
    return 2;
  }
  if (options.stationGiven) vigil::gui::rememberStation(options.stationFile);
  for (const QString& note : stationChoice.notes) printLine(stderr, QStringLiteral("vigil: ") + note);
  for (const std::string& problem : stationChoice.config.problems())
    printLine(stderr, QStringLiteral("vigil: ") + QString::fromStdString(problem));

  vigil::gui::MainWindow window;
  {
    QSettings settings;
    window.restoreSettings(settings);
  }
  window.setSavesSettingsOnClose(!screenshotRun);

  // Owned here, destroyed before the window: stop() joins the thread and turns lights off.
  auto station = std::make_unique<vigil::gui::LiveStation>(stationChoice.config);
  vigil::gui::CaptureWorker* worker = station->worker();
  vigil::gui::AnalysisRun analysis(worker);
  vigil::gui::connectWorkstation(window, *station, analysis);
  vigil::gui::IncidentRecorder recorder;
  vigil::gui::connectIncidents(window, recorder);
  // A camera going dark can be tampering: its outages go into the audit trail.
  QObject::connect(worker, &vigil::gui::CaptureWorker::cameraEvent, &recorder,
                   &vigil::gui::IncidentRecorder::recordCameraEvent);
  vigil::gui::SessionController session(window, recorder);
  vigil::gui::StationDocument stationDocument;
  stationDocument.setConfig(stationChoice.config, stationChoice.file);
  vigil::gui::CommissioningRoute commissioning(session, *station, stationDocument, recorder);
  if (!options.user.isEmpty()) {
    // A scripted run as a user of the station's log (--user, VIGIL_PASSWORD).
    try {
      auto store = std::make_shared<vigil::incidents::IncidentStore>(
          vigil::gui::IncidentRecorder::databasePath().toStdString());
      const vigil::incidents::Actor actor = store->login(options.user.toStdString(), password.toStdString());
      session.startWith(std::move(store), actor);
    } catch (const std::exception& e) {
      printLine(stderr, QStringLiteral("vigil: ") +
                            QCoreApplication::translate("main", "cannot log in as %1: %2")
                                .arg(options.user, QString::fromUtf8(e.what())));
      return 2;
    }
  } else if (options.demo) {
    // The demo runs as the simulated station's demo operator, without a login.
    QString error;
    if (!recorder.useDemoOperator(vigil::gui::IncidentRecorder::databasePath(), &error))
      printLine(stderr, QStringLiteral("vigil: ") +
                            QCoreApplication::translate("main", "incidents cannot be raised: %1").arg(error));
  } else if (!screenshotRun) {
    // A person at the workstation: the login comes first (the live video plays behind it).
    QString error;
    if (!session.start(vigil::gui::IncidentRecorder::databasePath(), &error))
      printLine(stderr, QStringLiteral("vigil: ") +
                            QCoreApplication::translate("main", "incidents cannot be raised: %1").arg(error));
    if (options.view == QLatin1String("review"))
      QObject::connect(&session, &vigil::gui::SessionController::sessionStarted, &session,
                       &vigil::gui::SessionController::openReview);
    if (options.view == QLatin1String("users"))
      QObject::connect(&session, &vigil::gui::SessionController::sessionStarted, &session,
                       &vigil::gui::SessionController::openUsers);
  }
  // File > Open station…: checked, remembered, then the workstation starts again on it.
  QObject::connect(&window, &vigil::gui::MainWindow::openStationRequested, &window, [&window, &options] {
    QStringList keep;
    if (!options.language.isEmpty()) keep << QStringLiteral("--lang") << options.language;
    if (vigil::gui::openStationAndRestart(&window, keep)) window.close();
  });
  QObject::connect(&app, &QCoreApplication::aboutToQuit, station.get(),
                   &vigil::gui::LiveStation::stop);
  vigil::gui::quitOnTerminationSignals(&app);

  std::unique_ptr<vigil::gui::ScreenshotRun> screenshot;
  if (screenshotRun) {
    screenshot = std::make_unique<vigil::gui::ScreenshotRun>(
        &window, options.screenshotPath, options.screenshotFrames, options.timeoutSeconds);
    QObject::connect(worker, &vigil::gui::CaptureWorker::failed, screenshot.get(),
                     &vigil::gui::ScreenshotRun::sourceFailed);
    screenshot->setDemo(options.demo);
    screenshot->setWaitForIncident(options.raise);
    QObject::connect(&recorder, &vigil::gui::IncidentRecorder::raised, screenshot.get(),
                     [&screenshot](qint64) { screenshot->incidentDone(true); });
    QObject::connect(&recorder, &vigil::gui::IncidentRecorder::spooled, screenshot.get(),
                     [&screenshot](qint64) { screenshot->incidentDone(false); });
    QObject::connect(&recorder, &vigil::gui::IncidentRecorder::failed, screenshot.get(),
                     [&screenshot](const QString&) { screenshot->incidentDone(false); });
    QObject::connect(screenshot.get(), &vigil::gui::ScreenshotRun::demoRequested, &window,
                     [&window, &station] { vigil::gui::startDemo(window, *station); });
    QObject::connect(&window, &vigil::gui::MainWindow::analysisShown, screenshot.get(),
                     &vigil::gui::ScreenshotRun::analysisShown);
    QObject::connect(
        screenshot.get(), &vigil::gui::ScreenshotRun::finished, &app,
        [](int code) { QCoreApplication::exit(code); }, Qt::QueuedConnection);
    screenshot->start();
  }

  if (options.raise) {
    // --raise: the demo's analysis goes into the log as soon as it is shown; the times on
    // stdout let another process measure when it appears elsewhere (the live review).
    QObject::connect(&window, &vigil::gui::MainWindow::analysisShown, &window,
                     [&window](bool ok) {
                       if (!ok) return;
                       printLine(stdout, QStringLiteral("raise asked at %1").arg(nowUtc()));
                       window.raiseIncident();
                     }, Qt::SingleShotConnection);
    QObject::connect(&recorder, &vigil::gui::IncidentRecorder::raised, &window, [](qint64 id) {
      printLine(stdout, QStringLiteral("incident %1 raised at %2").arg(id).arg(nowUtc()));
    });
  }

  if (options.demo && !screenshotRun) {
    // Interactive demo: once the first frame is shown.
    QObject::connect(window.cameraView(), &vigil::widgets::CameraView::firstFrameShown, &window,
                     [&window, &station] { vigil::gui::startDemo(window, *station); });
  }

  window.show();
  station->start();
  const int code = QApplication::exec();
  station->stop();
  return code;
}
