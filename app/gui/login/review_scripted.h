#pragma once
// `vigil --view review --user NAME --screenshot FILE [--wait-new]`: the review screen on the
// station's own incident log (the setting incidents/database, a file or a postgresql:// URI),
// logged in as NAME with the password in VIGIL_PASSWORD, for scripts and the guides'
// pictures. Without --wait-new the picture is saved once the newest incident is shown; with
// it, once an incident committed after the review opened is listed (on a server log: the
// LISTEN/NOTIFY refresh) and shown. Prints "review listening at T" once its list is loaded
// and "incident N listed at T" (UTC, ms) when the new one is in the list, so that a script
// can measure the live review's delay. Exit 0 saved, 1 nothing in time, 2 a bad login or a
// screenshot that cannot be written.

#include <QString>

namespace vigil::gui {

int runReviewScripted(const QString& log, const QString& user, const QString& password,
                      const QString& screenshotPath, int timeoutSeconds, bool waitNew);

}  // namespace vigil::gui
