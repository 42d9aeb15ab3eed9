#include "command_line.h"

#include "vigil/core/error.h"
#include "vigil/hw/sim/sim_scene.h"

#include <QLocale>

#include <cstdio>
#include <cstdlib>

namespace vigil::gui {

CommandLine::CommandLine()
    : version_({QStringLiteral("v"), QStringLiteral("version")}, tr("Print the version and exit.")),
      language_(QStringLiteral("lang"),
                tr("Language of the interface: fr or en (default: the "
                   "system's language)."),
                tr("language")),
      scene_(QStringLiteral("scene"),
             tr("Simulated scene: station, board, knife, umbrella or furniture (default: station)."),
             tr("scene"), QStringLiteral("station")),
      seed_(QStringLiteral("seed"), tr("Seed of the simulated scene (default: 1)."), tr("N"),
            QStringLiteral("1")),
      screenshot_(QStringLiteral("screenshot"),
                  tr("Start, wait for the first camera frames, save the whole window to FILE "
                     "(PNG) and exit."),
                  tr("FILE")),
      timeout_(QStringLiteral("timeout"),
               tr("With --screenshot: give up after SECONDS without a camera frame "
                  "(default: 30)."),
               tr("SECONDS"), QStringLiteral("30")),
      demo_(QStringLiteral("demo"),
            tr("Place the region on the held item of the simulated scene and run Illuminate "
               "& analyse; with --screenshot, save the window once the result is shown.")),
      view_(QStringLiteral("view"),
            tr("The screen to show: operator (default), review (the supervisor's incident "
               "review; with --demo as the demo supervisor on demo incidents), commissioning "
               "(the technician's zones and VP check; with --demo on a rendered station picture) "
               "or users (the admin's users window; with --demo on the demo users)."),
            tr("screen"), QStringLiteral("operator")),
      station_(QStringLiteral("station"),
               tr("Open the station configuration FILE (its cameras, lights and calibration). "
                  "Without it: the last station opened, else the built-in simulated station "
                  "(--scene, --seed)."),
               tr("FILE")),
      user_(QStringLiteral("user"),
            tr("With --screenshot: log in to the incident log (the setting incidents/database) as NAME, "
               "the password in the environment variable VIGIL_PASSWORD."),
            tr("NAME")),
      raise_(QStringLiteral("raise"),
             tr("With --demo: raise the analysed item as an incident; with --screenshot, save the window "
                "once it is raised.")),
      waitNew_(QStringLiteral("wait-new"),
               tr("With --view review --screenshot: save the window once an incident committed after the "
                  "review opened is listed and shown (the live review of a server log).")) {
  parser_.setApplicationDescription(
      tr("Vigil, the CCTV control room workstation: the live camera, its lights and the "
         "analyses."));
  parser_.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  parser_.addHelpOption();
  parser_.addOption(version_);
  parser_.addOption(language_);
  parser_.addOption(scene_);
  parser_.addOption(seed_);
  parser_.addOption(screenshot_);
  parser_.addOption(timeout_);
  parser_.addOption(demo_);
  parser_.addOption(view_);
  parser_.addOption(station_);
  parser_.addOption(user_);
  parser_.addOption(raise_);
  parser_.addOption(waitNew_);
}

bool CommandLine::unknownOptionsAreQtOptions() const {
  // The options QGuiApplication and QApplication take out of argv (see their documentation).
  static const QStringList qtOptions = {QStringLiteral("platform"),
                                        QStringLiteral("platformpluginpath"),
                                        QStringLiteral("platformtheme"),
                                        QStringLiteral("plugin"),
                                        QStringLiteral("qwindowgeometry"),
                                        QStringLiteral("qwindowicon"),
                                        QStringLiteral("qwindowtitle"),
                                        QStringLiteral("reverse"),
                                        QStringLiteral("session"),
                                        QStringLiteral("display"),
                                        QStringLiteral("geometry"),
                                        QStringLiteral("style"),
                                        QStringLiteral("stylesheet"),
                                        QStringLiteral("widgetcount"),
                                        QStringLiteral("qmljsdebugger"),
                                        QStringLiteral("nograb"),
                                        QStringLiteral("dograb"),
                                        QStringLiteral("sync"),
                                        QStringLiteral("name"),
                                        QStringLiteral("title"),
                                        QStringLiteral("visual")};
  const QStringList unknown = parser_.unknownOptionNames();
  if (unknown.isEmpty()) return false;
  for (const QString& name : unknown)
    if (!qtOptions.contains(name)) return false;
  return true;
}

void CommandLine::showHelpAndExit(const QStringList& arguments) {
  parser_.process(arguments);  // prints the help and exits for --help and --help-all
  std::fputs(qPrintable(parser_.helpText()), stdout);
  std::exit(0);
}

QString CommandLine::systemLanguage() {
  for (const QString& name : QLocale::system().uiLanguages())
    if (name.startsWith(QLatin1String("fr"))) return QStringLiteral("fr");
  return QStringLiteral("en");
}

CommandLine::Action CommandLine::parse(const QStringList& arguments) {
  options_ = LaunchOptions();
  error_.clear();
  if (!parser_.parse(arguments)) {
    error_ = parser_.errorText();
    return Action::Error;
  }
  // The language first: --help is printed in it.
  const QString language = parser_.value(language_).toLower();
  const bool languageOk = language == QLatin1String("fr") || language == QLatin1String("en");
  if (languageOk) options_.language = language;

  if (parser_.isSet(version_)) return Action::Version;
  if (parser_.isSet(QStringLiteral("help")) || parser_.isSet(QStringLiteral("help-all")))
    return Action::Help;
  if (!parser_.positionalArguments().isEmpty()) {
    error_ = tr("unexpected argument '%1' (see --help)").arg(parser_.positionalArguments()[0]);
    return Action::Error;
  }
  if (parser_.isSet(language_) && !languageOk) {
    error_ = tr("unknown language '%1': use fr or en").arg(parser_.value(language_));
    return Action::Error;
  }

  if (parser_.isSet(station_)) {
    options_.stationFile = parser_.value(station_);
    options_.stationGiven = true;
    if (options_.stationFile.isEmpty()) {
      error_ = tr("--station needs a file");
      return Action::Error;
    }
  }

  options_.scene = parser_.value(scene_);
  try {
    sim::sceneKindFromString(options_.scene.toStdString());
  } catch (const InputError&) {
    error_ = tr("unknown scene '%1': use station, board, knife, umbrella or furniture").arg(options_.scene);
    return Action::Error;
  }

  bool ok = false;
  const qulonglong seed = parser_.value(seed_).toULongLong(&ok);
  if (!ok || seed > 0xffffffffULL) {
    error_ = tr("the seed must be a whole number from 0 to 4294967295, not '%1'")
                 .arg(parser_.value(seed_));
    return Action::Error;
  }
  options_.seed = static_cast<quint32>(seed);

  if (parser_.isSet(screenshot_)) {
    options_.screenshotPath = parser_.value(screenshot_);
    if (options_.screenshotPath.isEmpty()) {
      error_ = tr("--screenshot needs a file name");
      return Action::Error;
    }
  }
  const int timeout = parser_.value(timeout_).toInt(&ok);
  if (!ok || timeout < 1 || timeout > 3600) {
    error_ =
        tr("the time-out must be from 1 to 3600 seconds, not '%1'").arg(parser_.value(timeout_));
    return Action::Error;
  }
  options_.timeoutSeconds = timeout;
  options_.demo = parser_.isSet(demo_);
  options_.view = parser_.value(view_);
  if (options_.view != QLatin1String("operator") && options_.view != QLatin1String("review") &&
      options_.view != QLatin1String("commissioning") && options_.view != QLatin1String("users")) {
    error_ = tr("unknown view '%1' (operator, review, commissioning or users)").arg(options_.view);
    return Action::Error;
  }
  options_.user = parser_.value(user_);
  options_.raise = parser_.isSet(raise_);
  options_.waitNew = parser_.isSet(waitNew_);
  if (parser_.isSet(user_) && (options_.user.isEmpty() || options_.screenshotPath.isEmpty())) {
    error_ = tr("--user needs a name and --screenshot (a person at the workstation logs in)");
    return Action::Error;
  }
  if (options_.raise && !options_.demo) {
    error_ = tr("--raise needs --demo (the demo's analysis is what is raised)");
    return Action::Error;
  }
  if (options_.waitNew && (options_.view != QLatin1String("review") || options_.screenshotPath.isEmpty() ||
                           options_.user.isEmpty())) {
    error_ = tr("--wait-new needs --view review, --screenshot and --user");
    return Action::Error;
  }
  return Action::Run;
}

}  // namespace vigil::gui
