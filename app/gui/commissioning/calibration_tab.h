#pragma once
// The commissioning Calibration tab of one camera: from the vanishing points accepted on
// the VP check's picture (two or three, of orthogonal directions), the focal length,
// principal point and rotation, with the horizon drawn on the picture; VPs that cannot be
// orthogonal are refused with the reason. The technician gives the metric scale — the
// camera height, or a known length on the floor (two clicks and its metres) — and the ruler
// measures floor distances and heights on the picture. "Accept calibration" puts it into
// the camera's configuration through the StationDocument (undoable until saved), accepted
// by the technician. The engine computes everything (calib/floor_model.h).

#include "vigil/calib/floor_model.h"
#include "vigil/core/vanishing_point.h"
#include "vigil/widgets/commissioning/ruler_tool.h"

#include <QImage>
#include <QPointer>
#include <QWidget>

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

class QButtonGroup;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QListWidget;
class QPushButton;
class QRadioButton;

namespace vigil::widgets {
class CameraView;
}

namespace vigil::gui {

class StationDocument;

class CalibrationTab : public QWidget {
  Q_OBJECT

 public:
  // A calibration as the tab holds it: for the picture shown.
  struct Intrinsics {
    std::vector<VanishingPoint> acceptedVps;
    double focal = 0, cx = 0, cy = 0;
    Eigen::Matrix3d cvFromWorld = Eigen::Matrix3d::Identity();
    double orthogonalityErrorDeg = 0;
  };

  explicit CalibrationTab(QWidget* parent = nullptr);

  // The camera whose calibration this is; its stored calibration is shown when there is one.
  void setStation(StationDocument* document, int camera);
  void setTechnician(const QString& name) { technician_ = name; }

  // The picture to calibrate on and the VPs detected on it (the VP check's), engine pixels.
  void setPicture(const cv::Mat& bgr, const std::vector<VanishingPoint>& detected);
  // The point where the technician's lines on the VP check meet (empty: none). "Add your
  // lines' point" puts it into the list as the direction chosen, ticked instead of the
  // detection of that direction (a zenith far outside a small picture is found better by
  // lines drawn along two poles far apart).
  void setManualVp(const std::optional<VanishingPoint>& vp);
  bool addManualVp(VpLabel label);
  bool hasPicture() const { return !picture_.empty(); }

  const std::optional<Intrinsics>& intrinsics() const { return intrinsics_; }
  std::optional<double> cameraHeight() const;
  // The floor as the calibration and scale give it; empty without both.
  std::optional<FloorModel> floor() const;
  QString resultText() const;
  QString measureText() const;

  widgets::CameraView* view() const { return view_; }
  widgets::RulerTool* ruler() const { return ruler_; }
  QListWidget* vpList() const { return vpList_; }
  QDoubleSpinBox* heightBox() const { return height_; }
  QDoubleSpinBox* knownLengthBox() const { return knownLength_; }
  void setRulerMode(widgets::RulerTool::Mode mode);

 public slots:
  void showLiveFrame(const QImage& frame);
  void takePicture();
  // From the checked VPs; false (reason shown) when refused.
  bool calibrate();
  // The camera height from the known length drawn and its metres; false with the reason.
  bool scaleFromKnownLength();
  // Into the camera's configuration (undoable until the station is saved).
  bool accept();
  void clearMeasurements();

 signals:
  void calibrationAccepted(int camera);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Pick {
    widgets::RulerTool::Mode mode;
    QPointF a, b;
  };
  void retranslate();
  void loadStored();
  void fillVpList(const std::vector<VanishingPoint>& preselected);
  void showIntrinsics();
  void picked(widgets::RulerTool::Mode mode, const QPointF& a, const QPointF& b);
  void remeasure();
  void showResult(const QString& text, bool error = false);
  void showMeasure(const QString& text, bool error = false);

  QPointer<StationDocument> document_;
  int camera_ = -1;
  QString technician_;
  cv::Mat picture_;
  QImage latestFrame_;
  std::vector<VanishingPoint> detected_;  // and the technician's points added to the list
  std::vector<bool> byHand_;
  std::optional<VanishingPoint> manual_;
  std::optional<Intrinsics> intrinsics_;
  bool fromDocument_ = false;  // intrinsics_ is the stored calibration
  bool accepting_ = false;
  std::vector<Pick> picks_;
  std::optional<Pick> known_;
  QString resultText_, measureText_;

  widgets::CameraView* view_ = nullptr;
  widgets::RulerTool* ruler_ = nullptr;
  QLabel* help_ = nullptr;
  QPushButton* pictureButton_ = nullptr;
  QGroupBox* vpGroup_ = nullptr;
  QListWidget* vpList_ = nullptr;
  QPushButton* calibrateButton_ = nullptr;
  QLabel* manualLabel_ = nullptr;
  QComboBox* manualLabelBox_ = nullptr;
  QPushButton* manualButton_ = nullptr;
  QLabel* result_ = nullptr;
  QGroupBox* scaleGroup_ = nullptr;
  QLabel* heightLabel_ = nullptr;
  QDoubleSpinBox* height_ = nullptr;
  QLabel* knownLabel_ = nullptr;
  QDoubleSpinBox* knownLength_ = nullptr;
  QPushButton* knownButton_ = nullptr;
  QGroupBox* rulerGroup_ = nullptr;
  QButtonGroup* modes_ = nullptr;
  QRadioButton* floorMode_ = nullptr;
  QRadioButton* heightMode_ = nullptr;
  QRadioButton* knownMode_ = nullptr;
  QPushButton* clearButton_ = nullptr;
  QLabel* measure_ = nullptr;
  QPushButton* acceptButton_ = nullptr;
};

}  // namespace vigil::gui
