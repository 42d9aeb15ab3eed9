#pragma once
// The camera switcher: the strip of the station's cameras (a tile each, with its picture
// and health) in its dock, and View > Live camera (Alt+1 … Alt+9). A click or a key asks
// for another camera; the strip and the menu go on marking the live one until the worker
// reports the new one (or the station refuses). No switch is asked for while an analysis
// runs: its frames would come from two cameras.

#include "vigil/widgets/station/station_panel.h"

#include <QElapsedTimer>
#include <QImage>
#include <QObject>
#include <QMap>
#include <QStringList>
#include <QVector>

class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;

namespace vigil::widgets {
class CameraStrip;
}

namespace vigil::gui {

class AnalysisController;
class StatusFields;

class CameraSwitcher : public QObject {
  Q_OBJECT

 public:
  // The dock and the menu are the window's children; the window places them.
  CameraSwitcher(QMainWindow* window, const StatusFields* status, const AnalysisController* analysis);

  widgets::CameraStrip* strip() const { return strip_; }
  QDockWidget* dock() const { return dock_; }
  QMenu* menu() const { return menu_; }
  int liveCamera() const { return liveCamera_; }
  // Another camera was asked for and is not live yet.
  bool switchPending() const { return switchPending_; }

  // The station's cameras, as the worker opened them (which one is live).
  void showCameras(const widgets::StationInfo& info);
  void requestCamera(int camera);
  void showSwitchRefused(const QString& reason);
  // A camera that is not live: its tile's picture (null: it could not be made).
  void showPreview(int camera, const QImage& image);
  // A camera's health from its watched source: while offline ("offline since 12:03:10") its
  // tile is red and says so, whatever previews or frame counts say.
  void showCameraHealth(int camera, const QString& text, bool healthy);
  // The live camera's frame: its tile's picture is renewed once a second.
  void showLiveFrame(const QImage& image);
  // The live camera failed: its tile loses its picture, no switch is under way.
  void showSourceFailed();
  void retranslate();

 signals:
  void cameraSwitchRequested(int camera);
  void switchPendingChanged();
  // For the status bar.
  void message(const QString& text, int timeoutMs);

 private:
  void setSwitchPending(bool pending);
  void showLiveCamera();  // the strip's tile and the menu's check
  void showActionTexts();
  void updateHealth() const;  // the live tile's, from the status fields

  const StatusFields* status_;
  const AnalysisController* analysis_;
  widgets::CameraStrip* strip_ = nullptr;
  QDockWidget* dock_ = nullptr;
  QMenu* menu_ = nullptr;
  QVector<QAction*> actions_;
  QStringList names_;     // the devices' names, in the strip's order
  int liveCamera_ = 0;    // the strip's tile of the live camera
  bool switchPending_ = false;
  QElapsedTimer thumbnailClock_;
  QMap<int, QString> offline_;  // cameras offline now, with their tile's text
};

}  // namespace vigil::gui
