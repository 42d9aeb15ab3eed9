#pragma once
// `vigil --view review --demo [--screenshot FILE]`: the review screen as the demo
// supervisor on demo incidents, in a temporary incident log (removed on exit) that the
// simulated station fills (app/common demo incidents). With a screenshot file: saved once
// the newest incident is shown, then exit 0 (1 after the time-out, 2 when it cannot be
// written).

#include <QString>

namespace vigil::gui {

int runReviewDemo(const QString& screenshotPath, int timeoutSeconds);

// `vigil --view users --demo [--screenshot FILE]`: the admin's users window on the simulated
// station's demo users (random passwords, never shown), in a temporary incident log; the
// screenshot is saved once the list is loaded.
int runUsersDemo(const QString& screenshotPath, int timeoutSeconds);

}  // namespace vigil::gui
