#pragma once
// The commissioning Depth tab: the depth camera's cloud and its planes in 3D (sequential
// RANSAC with regions, as `vigil-cli planes`), the planes' normals against the colour
// camera's VPs (the floor against the vertical VP, each wall against the horizontal VPs,
// over 2° "VP or calibration suspect") and the camera height from the floor plane. A bad
// depth frame or a lost sensor is said in the panel; nothing else stops.

#include <Eigen/Core>
#include <QFutureWatcher>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "vigil/core/vanishing_point.h"
#include "vigil/planes/plane_extraction.h"
#include "vigil/planes/vp_agreement.h"

class QLabel;
class QPushButton;

namespace vigil::hw {
struct DepthFrame;
class DepthSource;
}  // namespace vigil::hw

namespace vigil::widgets {
class CloudView3D;
}

namespace vigil::gui {

// What one depth frame gave (made off the GUI thread).
struct DepthTabResult {
  std::vector<Eigen::Vector3f> points;
  planes::PlaneResult planes;
  std::optional<planes::VpAgreement> agreement;
  QString error;  // non-empty: the frame gave nothing, this says why
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

class DepthTab : public QWidget {
  Q_OBJECT

 public:
  explicit DepthTab(QWidget* parent = nullptr);
  ~DepthTab() override;

  // The colour camera's intrinsics and VPs the planes are checked against. Without them the
  // tab shows the planes and the height from the depth camera only.
  void setColourCalibration(const Eigen::Matrix3d& K, const std::vector<VanishingPoint>& vps);
  // "Capture depth" grabs a frame from it (the station's depth sensor of this camera).
  void setDepthSource(std::shared_ptr<hw::DepthSource> source);
  // No source: why (the camera has none, or its sensor could not be opened), shown as it is.
  void setDepthSourceProblem(const QString& problem);
  // Finds the planes of this frame off the GUI thread; planesReady() when done.
  void showDepthFrame(const hw::DepthFrame& frame);

  bool busy() const { return watcher_.isRunning(); }
  QString resultText() const;
  const std::optional<DepthTabResult>& result() const { return result_; }
  widgets::CloudView3D* view() const { return view_; }  // null when built without VTK

 public slots:
  void capture();

 signals:
  void planesReady();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void finished();
  void showText();

  std::shared_ptr<hw::DepthSource> source_;
  std::optional<Eigen::Matrix3d> colourK_;
  std::vector<VanishingPoint> vps_;
  QFutureWatcher<DepthTabResult> watcher_;
  std::optional<DepthTabResult> result_;
  QString sourceError_;

  widgets::CloudView3D* view_ = nullptr;
  QLabel* noView_ = nullptr;
  QLabel* help_ = nullptr;
  QLabel* text_ = nullptr;
  QPushButton* captureButton_ = nullptr;
  QPushButton* cameraButton_ = nullptr;
  QPushButton* topButton_ = nullptr;
  QPushButton* frontButton_ = nullptr;
};

}  // namespace vigil::gui
