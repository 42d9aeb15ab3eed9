#pragma once
// What the workstation checks before it opens a window, so that a broken home folder gives a
// clear message instead of a silent loss: a data folder it can write (incident log, zones,
// commissioning logs) and a settings file it can read.

#include <QCoreApplication>
#include <QString>

namespace vigil::gui {

class StartupChecks {
  Q_DECLARE_TR_FUNCTIONS(vigil::gui::StartupChecks)

 public:
  // Empty when the application data folder exists (or can be made) and a file can be
  // written in it; else one line naming the folder, the reason and what to do.
  static QString dataFolderProblem();

  // A settings file that QSettings cannot parse, or that holds NUL bytes (a file zeroed by a
  // power cut), is renamed to <file>.corrupt-<UTC time> so that the defaults apply and the
  // old file stays for inspection. Returns one line naming both files (empty: nothing done;
  // a file that cannot be renamed is named too).
  static QString setAsideCorruptSettings();

  // Tells the user: "vigil: <line>" on stderr and, when `interactive` (not a scripted
  // screenshot run), a message box (a critical one when Vigil cannot start).
  static void tell(const QString& line, bool interactive, bool critical);
};

}  // namespace vigil::gui
