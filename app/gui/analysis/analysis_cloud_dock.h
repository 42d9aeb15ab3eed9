#pragma once
// The operator's 3D dock beside the analysis maps: the analysed region's points with the
// photometric normals as needles (analysis_scene.h builds them; CloudView3D draws them), and
// a line saying where the points come from (the depth sensor, or a plane at the item's
// distance when the camera has no depth). Built without VTK it says so instead of drawing.

#include "analysis/analysis_scene.h"

#include <QObject>

class QDockWidget;
class QLabel;
class QMainWindow;

namespace vigil::widgets {
class CloudView3D;
}

namespace vigil::gui {

class AnalysisCloudDock : public QObject {
  Q_OBJECT

 public:
  // The dock is the window's child; the window places it.
  explicit AnalysisCloudDock(QMainWindow* window);

  QDockWidget* dock() const { return dock_; }
  // Null when built without VTK.
  widgets::CloudView3D* view() const { return view_; }
  const AnalysisCloud& cloud() const { return cloud_; }
  QString sourceText() const;

  // A new analysis (or a failed one: the view empties).
  void showResult(const AnalysisResult& result);
  void clear();
  void retranslate();

 private:
  void updateText();

  QDockWidget* dock_ = nullptr;
  QLabel* source_ = nullptr;
  widgets::CloudView3D* view_ = nullptr;
  AnalysisCloud cloud_;
};

}  // namespace vigil::gui
