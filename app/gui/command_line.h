#pragma once
// The options of `vigil`, parsed with QCommandLineParser. Parsing needs no application
// object (so `vigil --version` works without a display); the descriptions are translated
// with whatever translator is installed when the CommandLine is built.

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QString>
#include <QStringList>

namespace vigil::gui {

struct LaunchOptions {
  QString language;  // "fr" or "en"; empty: from the system locale
  QString scene = QStringLiteral("station");
  quint32 seed = 1;
  QString screenshotPath;  // non-empty: save the window there after the first frames, exit
  int screenshotFrames = 3;
  int timeoutSeconds = 30;  // screenshot: give up after this long without a frame
  // Scripted demo: the region on the held item of the simulated scene, Illuminate &
  // analyse, then (with --screenshot) the picture once the result is shown.
  bool demo = false;
  // "operator" or "review" (the supervisor's incident review).
  QString view = QStringLiteral("operator");
  // A station configuration file (vigil-cli station init, or saved at commissioning); empty:
  // the last station opened (File > Open station), else the built-in simulated station.
  QString stationFile;
  bool stationGiven = false;  // --station on the command line (beats the remembered one)
  // A scripted run (--screenshot) logged in as this user of the incident log (the password
  // in VIGIL_PASSWORD, as vigil-cli takes it) instead of the demo operator or nobody.
  QString user;
  // With --demo: the analysed item raised as an incident; the screenshot waits for it.
  bool raise = false;
  // With --view review --screenshot: saved once an incident committed after the review
  // opened is listed (the live review) and shown.
  bool waitNew = false;
};

class CommandLine {
  Q_DECLARE_TR_FUNCTIONS(vigil::gui::CommandLine)

 public:
  enum class Action { Run, Version, Help, Error };

  CommandLine();

  // `arguments` includes the program name first, as QCoreApplication::arguments() does.
  Action parse(const QStringList& arguments);

  LaunchOptions options() const { return options_; }
  // One line saying what is wrong (Action::Error).
  QString errorText() const { return error_; }
  // True when the parser did not know an option (it may be one of Qt's own, such as
  // -platform, which QApplication removes from the arguments).
  bool hasUnknownOptions() const { return !parser_.unknownOptionNames().isEmpty(); }
  // True when every unknown option is one that QApplication takes (-platform, -style...):
  // the arguments must then be parsed again once QApplication has removed them.
  bool unknownOptionsAreQtOptions() const;
  QString helpText() const { return parser_.helpText(); }
  // Prints the help (with Qt's options for --help-all) and exits with code 0. Needs a
  // QCoreApplication.
  [[noreturn]] void showHelpAndExit(const QStringList& arguments);

  // "fr" when the system's UI language is French, else "en".
  static QString systemLanguage();

 private:
  QCommandLineParser parser_;
  QCommandLineOption version_;
  QCommandLineOption language_;
  QCommandLineOption scene_;
  QCommandLineOption seed_;
  QCommandLineOption screenshot_;
  QCommandLineOption timeout_;
  QCommandLineOption demo_;
  QCommandLineOption view_;
  QCommandLineOption station_;
  QCommandLineOption user_;
  QCommandLineOption raise_;
  QCommandLineOption waitNew_;
  LaunchOptions options_;
  QString error_;
};

}  // namespace vigil::gui
