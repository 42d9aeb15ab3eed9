// Evidence ▸ Rotate the station key: the supervisor's GUI path to StationKey rotation (the
// CLI's is `incidents key rotate`). On the store's thread like every other store call.
#include <QLabel>
#include <QMessageBox>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

#include "review_window.h"
#include "vigil/incidents/station_key.h"

namespace vigil::gui {

void ReviewWindow::askKeyRotation() {
  if (keyWatcher_.isRunning()) return;
  const auto answer = QMessageBox::question(
      this, tr("Rotate the station key"),
      tr("A new key will sign every later export. The exports signed so far keep verifying, named as signed "
         "by a retired key of this station. Tell the recipients the new fingerprint.\n\nRotate the station key now?"));
  if (answer == QMessageBox::Yes) startKeyRotation();
}

void ReviewWindow::startKeyRotation() {
  if (keyWatcher_.isRunning()) return;
  std::shared_ptr<incidents::IncidentStore> s = store_;
  const incidents::Actor a = actor_;
  status_->setText(tr("Rotating the station key…"));
  keyWatcher_.setFuture(QtConcurrent::run(storeThread_, [s, a]() -> QString {
    try {
      const incidents::KeyRotation r =
          s->rotateStationKey(a, incidents::StationKey::pathForDatabase(s->path()));
      return ReviewWindow::tr("Station key rotated: the new key is %1, the retired one %2")
          .arg(QString::fromStdString(r.newFingerprint), QString::fromStdString(r.retiredFingerprint));
    } catch (const std::exception& e) {
      return QStringLiteral("!") + ReviewWindow::tr("The station key was not rotated: %1").arg(QString::fromUtf8(e.what()));
    }
  }));
}

}  // namespace vigil::gui
