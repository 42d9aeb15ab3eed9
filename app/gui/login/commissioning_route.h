#pragma once
// Technicians' route to the commissioning screen: Session ▸ Commissioning (F12, technicians
// and admins; the session controller shows it) opens one CommissioningWindow for the live
// camera, fed with its frames; zones saved there replace the live zone watch's zones at
// once; locking the session closes it.

#include <QObject>
#include <QPointer>
#include <QString>

namespace vigil::gui {

class CommissioningWindow;
class LiveStation;
class SessionController;

class CommissioningRoute : public QObject {
  Q_OBJECT

 public:
  CommissioningRoute(SessionController& session, LiveStation& station, QObject* parent = nullptr);
  ~CommissioningRoute() override;

  CommissioningWindow* window() const;

 public slots:
  void open(const QString& technician);

 private:
  LiveStation& station_;
  QString camera_;
  QPointer<CommissioningWindow> window_;
};

}  // namespace vigil::gui
