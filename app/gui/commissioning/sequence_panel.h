#pragma once
// The Test sequence of the Camera & lights tab: the capture sequence run on the camera's
// opened rig off the GUI thread (rig_checks.h), its ambient and light frames side by side,
// and under each light frame the brightness rise it gave over ambient in the region (the
// central half, or a rectangle drawn on the ambient frame). A light that did not switch, or
// a settle time too short for the camera's delay, shows as no rise.

#include "rig_checks.h"

#include <QFutureWatcher>
#include <QGroupBox>
#include <QVector>

#include <optional>

class QGridLayout;
class QLabel;
class QPushButton;

namespace vigil::widgets {
class CameraView;
class RoiTool;
}  // namespace vigil::widgets

namespace vigil::gui {

class SequencePanel : public QGroupBox {
  Q_OBJECT

 public:
  explicit SequencePanel(QWidget* parent = nullptr);
  ~SequencePanel() override;

  // What runs: the camera's configuration as it stands, and the devices (tests: a fake USB).
  void setCamera(const hw::CameraConfig& camera) { camera_ = camera; }
  void setDevices(const hw::RigDevices& devices) { devices_ = devices; }

  bool running() const { return watcher_.isRunning(); }
  const std::optional<SequenceTest>& result() const { return result_; }
  QString text() const { return text_; }
  QVector<widgets::CameraView*> views() const { return views_; }
  QVector<QLabel*> captions() const { return captions_; }
  widgets::RoiTool* regionTool() const { return roi_; }
  QPushButton* runButton() const { return runButton_; }

 public slots:
  void run();

 signals:
  void finished();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void done();
  void showFrames();
  void measure();
  void showText(const QString& text, bool error);

  hw::CameraConfig camera_;
  hw::RigDevices devices_;
  QFutureWatcher<SequenceTest> watcher_;
  std::optional<SequenceTest> result_;
  QString text_;
  bool error_ = false;

  QPushButton* runButton_ = nullptr;
  QLabel* status_ = nullptr;
  QGridLayout* frames_ = nullptr;
  QVector<widgets::CameraView*> views_;
  QVector<QLabel*> captions_;
  widgets::RoiTool* roi_ = nullptr;
};

}  // namespace vigil::gui
