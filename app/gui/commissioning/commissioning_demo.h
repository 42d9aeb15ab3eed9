#pragma once
// `vigil --view commissioning --demo [--screenshot FILE]`: the technician's commissioning
// screen on a rendered picture of the simulated station, worked through as a technician
// would: the band outlined, the colours clustered and the band's cluster made a zone inside
// the outline; the VPs detected and checked against two lines along the rails. Files go to a
// temporary folder, never the user's zones. With a screenshot path: saves the window once
// the work is done and exits (1 on timeout, 2 when the file cannot be written).

#include <QString>

namespace vigil::gui {

int runCommissioningDemo(const QString& screenshotPath, int timeoutSeconds);

}  // namespace vigil::gui
