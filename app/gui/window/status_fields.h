#pragma once
// The status bar's fields about the live camera: its source, its frame rate, the last
// frame's number and the lights. It keeps what they show (whether the source is connected
// or failed, the frame meter) and writes the frame's texts at most 4 times a second: each
// change lays the status bar out again.

#include "vigil/widgets/common/frame_rate_meter.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QVector>

class QLabel;
class QWidget;

namespace vigil::gui {

class StatusFields : public QObject {
  Q_OBJECT

 public:
  // The labels are children of `parent` (the window that lays them out).
  explicit StatusFields(QWidget* parent);

  QLabel* sourceLabel() const { return source_; }
  QLabel* fpsLabel() const { return fps_; }
  QLabel* frameLabel() const { return frame_; }
  QLabel* lightsLabel() const { return lights_; }

  // The live source: connected to `sourceName` (the device's name), or failed.
  // `calibrated` false: the camera has no calibration, and the status bar says so.
  void showConnected(const QString& sourceName, bool calibrated = true);
  void showSourceFailed(const QString& message);
  bool connected() const { return connected_; }
  QString sourceName() const { return sourceName_; }
  QString sourceError() const { return sourceError_; }
  // Connected and not failed: the source gives pictures.
  bool sourceUsable() const { return connected_ && sourceError_.isEmpty(); }

  void addFrame(quint64 sequence, qint64 exposureNs);
  // The frames so far belong to a camera given up (another one, or a failure).
  void forgetFrames();
  bool hasFrame() const { return hasFrame_; }
  double fps() const { return meter_.fps(); }

  void showLightStates(const QVector<bool>& states);

  // "source", "fps", "frame" or "lights" as shown (the frame's texts brought up to date).
  QString text(const QString& key) const;
  void retranslate();

 signals:
  // The frame rate and number were written (at most 4 times a second).
  void frameTextsShown() const;

 private:
  void showSourceText();
  void showLightsText();
  void flushFrameTexts() const;

  QLabel* source_ = nullptr;
  QLabel* fps_ = nullptr;
  QLabel* frame_ = nullptr;
  QLabel* lights_ = nullptr;
  bool connected_ = false;
  QString sourceName_;
  bool calibrated_ = true;
  QString sourceError_;
  QVector<bool> lightStates_;
  widgets::FrameRateMeter meter_;
  quint64 lastSequence_ = 0;
  bool hasFrame_ = false;
  mutable QElapsedTimer clock_;  // since the frame's texts were last written
  mutable bool dirty_ = false;
  QTimer timer_;                 // writes the last frame's texts
};

}  // namespace vigil::gui
