#pragma once
// The live normals: while Live normals is on and a region is drawn on a camera that can
// cycle its lights, the maps of each light cycle inside the region in their dock, their
// needles over the picture, and the maps' rate in the status bar. It asks for the region
// and shows what the maps worker sends.

#include "station/live_maps.h"
#include "vigil/widgets/common/frame_rate_meter.h"

#include <QElapsedTimer>
#include <QObject>
#include <QRect>

class QAction;
class QDockWidget;
class QLabel;
class QMainWindow;

namespace vigil::widgets {
class CameraView;
class NeedleOverlay;
class NormalMapView;
}  // namespace vigil::widgets

namespace vigil::gui {

class LiveNormalsDock : public QObject {
  Q_OBJECT

 public:
  // The dock and the maps' status label are the window's children; the window places them.
  // The needles go over `view`'s picture.
  LiveNormalsDock(QMainWindow* window, widgets::CameraView* view);

  widgets::NormalMapView* mapView() const { return mapView_; }
  QDockWidget* dock() const { return dock_; }
  widgets::NeedleOverlay* needles() const { return needles_; }
  QAction* liveAction() const { return liveAction_; }
  QAction* needlesAction() const { return needlesAction_; }
  QLabel* statusLabel() const { return status_; }
  QRect liveRegion() const { return liveRegion_; }
  double mapsPerSecond() const { return meter_.fps(); }
  quint64 mapsShown() const { return mapsShown_; }

  // The operator's region (empty: none) and whether the camera can cycle its lights now;
  // the live region is the region while Live normals is on and the lights can cycle.
  void setRegion(const QRect& roi, bool lightsCanCycle);
  void showMap(const LiveMap& map);
  void showError(const QString& message);
  void retranslate();

 signals:
  // The live normals are wanted inside this region (empty: stop the light cycle).
  void liveRegionChanged(const QRect& imageRoi);
  // showMap() is done with a map (the maps worker may send the next one).
  void mapAccepted();
  // For the status bar.
  void message(const QString& text, int timeoutMs);

 private:
  void updateRegion();
  void showRegionTexts();  // the placeholder and the rate, from the region and the maps

  widgets::NormalMapView* mapView_ = nullptr;
  QDockWidget* dock_ = nullptr;
  widgets::NeedleOverlay* needles_ = nullptr;
  QAction* liveAction_ = nullptr;
  QAction* needlesAction_ = nullptr;
  QLabel* status_ = nullptr;
  QRect roi_;
  bool lightsCanCycle_ = false;
  QRect liveRegion_;
  widgets::FrameRateMeter meter_;
  quint64 mapsShown_ = 0;
  QElapsedTimer textClock_;  // the maps' texts, 4 times a second
};

}  // namespace vigil::gui
