#pragma once
// File > Open station…: the operator picks a station file; it is checked before anything
// changes (a file that cannot be used is named and nothing else happens), remembered, and
// the workstation starts again on it (every light off, the log-in again), so that every
// camera, light and calibration comes from the new file.

#include <QStringList>

class QWidget;

namespace vigil::gui {

// Returns true when the workstation is to quit for its restart on the chosen file (the new
// process has been started with `extraArguments` and --station FILE).
bool openStationAndRestart(QWidget* parent, const QStringList& extraArguments);

}  // namespace vigil::gui
