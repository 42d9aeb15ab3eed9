#pragma once
// SIGINT / SIGTERM / SIGHUP end the workstation the ordinary way (windows closed, then
// QCoreApplication::quit), so that the capture thread is joined and every light is switched off
// even when the session is closed or the process is stopped from a terminal. The handler only
// writes a byte to a socket pair (async-signal-safe); a QSocketNotifier in the GUI thread quits.

class QObject;

namespace vigil::gui {

// Installs the handlers once; `parent` owns the notifier (the application object).
// Returns false (and installs nothing) when the socket pair cannot be made.
bool quitOnTerminationSignals(QObject* parent);

}  // namespace vigil::gui
