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

class IncidentRecorder;
class StationDocument;

class CommissioningRoute : public QObject {
  Q_OBJECT

 public:
  // `document`: the open station's configuration, which the technician's tabs edit; its saves
  // go into the audit trail through `recorder` and to the live station.
  CommissioningRoute(SessionController& session, LiveStation& station, StationDocument& document,
                     IncidentRecorder& recorder, QObject* parent = nullptr);
  ~CommissioningRoute() override;

  CommissioningWindow* window() const;

 public slots:
  void open(const QString& technician);

 private:
  LiveStation& station_;
  StationDocument& document_;
  QString camera_;
  int cameraIndex_ = 0;
  QPointer<CommissioningWindow> window_;
};

}  // namespace vigil::gui
