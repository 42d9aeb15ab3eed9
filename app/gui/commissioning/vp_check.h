#pragma once
// The technician's check of the vanishing points (commissioning): on a still picture from
// the live camera, Vigil detects the VPs (off the GUI thread) and shows them with their
// support lines; the technician drags lines by hand along edges that run to one VP (the
// rails, the platform edge). The engine intersects them (vp/manual_vp.h) and the panel says
// how far the hand-drawn VP lies from the nearest detection, as an angle between viewing rays
// (with the detection's focal length) and in pixels. "Record check" appends the check to
// the camera's commissioning log (<application data folder>/commissioning/<camera>-vp-checks
// .jsonl, one JSON object per line: time, camera, technician, both VPs, lines, angle, and
// every detected VP with its support and whether it is secondary).
// Below the picture a table lists the detected VPs, best first (vp_rows.h), the secondary
// ones (outside the Manhattan frame) marked; selecting a row highlights that VP's lines.
// "Enhance from 6 frames" takes six live frames 2 s apart, fuses them (enhance_capture.h)
// and detects on the enhanced picture; a second click cancels.

#include "vigil/vp/manual_vp.h"
#include "vigil/vp/vp_detector.h"

#include <QFutureWatcher>
#include <QImage>
#include <QWidget>

#include <opencv2/core.hpp>
#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;

namespace vigil::widgets {
class CameraView;
class LineTool;
class VpOverlay;
class VpTable;
}  // namespace vigil::widgets

namespace vigil::gui {

class EnhanceCapture;

// What one check found.
struct VpCheckResult {
  ManualVp manual;
  int nearest = -1;              // index into the detection's vps (-1: none)
  double angleDeg = 0.0;         // between the manual VP and the nearest detection
  std::optional<double> pixels;  // their distance when both are finite
};

class VpCheck : public QWidget {
  Q_OBJECT

 public:
  explicit VpCheck(QWidget* parent = nullptr);
  ~VpCheck() override;

  // The camera being checked and the technician recorded with each check.
  void setCamera(const QString& camera, const QString& logFile = QString());
  void setTechnician(const QString& name) { technician_ = name; }
  QString logFile() const { return logFile_; }

  void setPicture(const cv::Mat& bgr);
  // A still from a file (the camera's full-resolution snapshot); false (reason shown) when
  // it cannot be read.
  bool openPicture(const QString& file);
  bool hasPicture() const { return !picture_.empty(); }
  const cv::Mat& picture() const { return picture_; }
  bool detecting() const { return watcher_.isRunning(); }
  const std::optional<VpResult>& detection() const { return detection_; }
  const std::optional<VpCheckResult>& check() const { return check_; }
  QString resultText() const;
  widgets::CameraView* view() const { return view_; }
  widgets::LineTool* lineTool() const { return lineTool_; }
  widgets::VpTable* vpTable() const { return table_; }
  widgets::VpOverlay* overlay() const { return overlay_; }
  EnhanceCapture* enhancer() const { return enhance_; }
  QPushButton* enhanceButton() const { return enhanceButton_; }

 public slots:
  void showLiveFrame(const QImage& frame);
  void takePicture();
  void detect();
  void clearLines();
  // Appends the current check to the log; false (reason shown) without a check or on error.
  bool recordCheck();

 signals:
  void detectionReady();
  void checkRecorded(const QString& file);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void detected();
  void recompute();
  void showRows();
  void updateEnhanceButton();
  void showText(const QString& text, bool error = false);

  QString camera_, logFile_, technician_;
  cv::Mat picture_;
  QImage latestFrame_;
  std::optional<VpResult> detection_;
  std::optional<VpCheckResult> check_;
  QFutureWatcher<VpResult> watcher_;
  QString text_;
  std::optional<cv::Size> enhancedSize_;  // the picture is the enhancement of live frames

  widgets::CameraView* view_ = nullptr;
  widgets::LineTool* lineTool_ = nullptr;
  widgets::VpOverlay* overlay_ = nullptr;
  widgets::VpTable* table_ = nullptr;
  QLabel* tableNote_ = nullptr;
  EnhanceCapture* enhance_ = nullptr;
  QPushButton* enhanceButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* help_ = nullptr;
  QLabel* result_ = nullptr;
  QPushButton* pictureButton_ = nullptr;
  QPushButton* openButton_ = nullptr;
  QPushButton* detectButton_ = nullptr;
  QPushButton* clearButton_ = nullptr;
  QPushButton* recordButton_ = nullptr;
};

}  // namespace vigil::gui
