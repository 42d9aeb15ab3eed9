#pragma once
// The technician's commissioning screen: the danger-zone editor and the check of the
// vanishing points, one tab each, both fed with the live camera's frames. A window of its
// own beside the operator's (never modal: live video goes on).

#include <QImage>
#include <QWidget>

class QTabWidget;

namespace vigil::gui {

class DepthTab;
class VpCheck;
class ZoneEditor;

class CommissioningWindow : public QWidget {
  Q_OBJECT

 public:
  explicit CommissioningWindow(QWidget* parent = nullptr);

  // The camera being commissioned and who does it. Its zones file and check log are the
  // default ones (application data folder) unless given.
  void setCamera(const QString& camera, const QString& zonesFile = QString(), const QString& checkLog = QString());
  void setTechnician(const QString& name);
  QString camera() const { return camera_; }

  ZoneEditor* zoneEditor() const { return zones_; }
  VpCheck* vpCheck() const { return vps_; }
  DepthTab* depthTab() const { return depth_; }
  QTabWidget* tabs() const { return tabs_; }

 public slots:
  void showLiveFrame(const QImage& frame);

 signals:
  // The zones file of `camera` was saved (the live zone watch may reload it).
  void zonesSaved(const QString& camera, const QString& file);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();

  QString camera_;
  QTabWidget* tabs_ = nullptr;
  ZoneEditor* zones_ = nullptr;
  VpCheck* vps_ = nullptr;
  DepthTab* depth_ = nullptr;
};

}  // namespace vigil::gui
