#pragma once
// The technician's danger-zone editor (commissioning): on a still picture of the empty
// scene taken from the live camera, outline zones with the polygon tool, cluster the
// picture's colours (fuzzy C-means with the automatic count, off the GUI thread) and make
// a zone of one cluster (the yellow band), restricted to the selected outline when one is
// selected. Every change is checked by the engine (zones::CameraZones::check: simple
// polygons inside the picture, unique names) before it is applied, is undoable (Ctrl+Z /
// Ctrl+Shift+Z), and is kept only when saved (Ctrl+S) to the camera's zones file
// (zonesFilePath), written all-or-nothing by the engine. Nothing here blocks the live video.

#include "vigil/segment/fuzzy_cmeans.h"
#include "vigil/zones/zone.h"

#include <QFutureWatcher>
#include <QImage>
#include <QWidget>

#include <opencv2/core.hpp>

class QAction;
class QLabel;
class QListWidget;
class QPushButton;
class QUndoStack;

namespace vigil::widgets {
class CameraView;
class ClusterOverlay;
class PolygonTool;
class ZoneOverlay;
}  // namespace vigil::widgets

namespace vigil::gui {

class ZoneEditor : public QWidget {
  Q_OBJECT

 public:
  explicit ZoneEditor(QWidget* parent = nullptr);
  ~ZoneEditor() override;

  // The camera being commissioned; loads its zones file when there is one (errors shown,
  // the zones then start empty). `file` empty: zonesFilePath(camera). `saveFile`: where
  // Save writes (empty: `file`); the file read from then on.
  void setCamera(const QString& camera, const QString& file = QString(), const QString& saveFile = QString());
  QString camera() const { return camera_; }
  QString filePath() const { return file_; }
  QString saveFilePath() const { return saveFile_; }
  // Where the last save set a file in the way aside (empty: none).
  QString keptAside() const { return keptAside_; }

  // The zones as edited (saved or not) and whether they differ from the file.
  const zones::CameraZones& zones() const { return zones_; }
  bool modified() const;
  QUndoStack* undoStack() const { return undo_; }

  // Applies `next` as one undoable change named `text` when the engine accepts it; returns
  // false (and shows the engine's reason) otherwise.
  bool change(const zones::CameraZones& next, const QString& text);
  // The still picture zones are drawn and clustered on (8-bit BGR); also shown.
  void setPicture(const cv::Mat& bgr);
  bool hasPicture() const { return !picture_.empty(); }
  // The colour clusters of the picture (after clusterColours() finished).
  const segment::FcmResult& clusters() const { return clusters_; }
  bool clustering() const { return watcher_.isRunning(); }
  QString statusText() const;
  widgets::PolygonTool* polygonTool() const { return polygonTool_; }
  widgets::CameraView* view() const { return view_; }
  QListWidget* zoneList() const { return zoneList_; }
  QListWidget* clusterList() const { return clusterList_; }

 public slots:
  // A live frame: shown until a still picture is taken; the latest is kept for takePicture.
  void showLiveFrame(const QImage& frame);
  // The latest live frame becomes the still picture.
  void takePicture();
  void startOutline();
  void clusterColours();
  // A colour-cluster zone from the selected cluster (restricted to the selected outline).
  void addClusterZone();
  void removeSelectedZone();
  void renameSelectedZone(const QString& name);
  bool save();
  void revert();

 signals:
  // The zones file was written.
  void saved(const QString& file);
  // clusterColours() finished (or failed: statusText says why).
  void clustersReady();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void showStatus(const QString& text, bool error = false);
  void refresh();  // list, overlays, actions from zones_
  void addOutline(const QPolygonF& polygon);
  void clustered();
  QString uniqueName(const QString& base) const;
  int selectedZone() const;

  friend class ZonesCommand;
  void apply(const zones::CameraZones& zones);

  // The file in the way of a save, when it may not be overwritten, renamed aside; empty
  // when there is none. False (status set) when it could not be moved.
  bool setAsideIfNeeded(QString* keptAs);

  QString camera_, file_, saveFile_, keptAside_;
  zones::CameraZones zones_, savedZones_;
  cv::Mat picture_;
  QImage latestFrame_;
  segment::FcmResult clusters_;
  QFutureWatcher<segment::FcmResult> watcher_;
  QString status_;
  bool statusIsError_ = false;

  widgets::CameraView* view_ = nullptr;
  widgets::PolygonTool* polygonTool_ = nullptr;
  widgets::ZoneOverlay* zoneOverlay_ = nullptr;
  widgets::ClusterOverlay* clusterOverlay_ = nullptr;
  QUndoStack* undo_ = nullptr;
  QListWidget* zoneList_ = nullptr;
  QListWidget* clusterList_ = nullptr;
  QLabel* title_ = nullptr;
  QLabel* help_ = nullptr;
  QLabel* statusLabel_ = nullptr;
  QLabel* zonesHeading_ = nullptr;
  QLabel* clustersHeading_ = nullptr;
  QPushButton* pictureButton_ = nullptr;
  QPushButton* outlineButton_ = nullptr;
  QPushButton* clusterButton_ = nullptr;
  QPushButton* clusterZoneButton_ = nullptr;
  QPushButton* removeButton_ = nullptr;
  QPushButton* saveButton_ = nullptr;
  QPushButton* revertButton_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;
  QAction* saveAction_ = nullptr;
  QAction* deleteAction_ = nullptr;
};

}  // namespace vigil::gui
