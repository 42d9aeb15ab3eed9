#pragma once
// The ruler of the commissioning Calibration tab: two clicks on the picture pick a
// measurement — two floor points (a distance), a floor point and a point straight above it
// (a height), or the two ends of a known length on the floor (the metric scale). The tool
// only collects the clicks and draws what it is given: the engine measures (calib/
// floor_model.h), the caller adds the measurement with its label, and sets the horizon.
// Esc abandons a first click, Backspace removes the last measurement. Points are in image
// pixels (continuous: pixel (i, j) covers [i, i + 1)).

#include "vigil/widgets/camera/camera_tool.h"

#include <QLineF>
#include <QSize>
#include <QVector>

#include <optional>

namespace vigil::widgets {

class RulerTool : public CameraTool {
  Q_OBJECT

 public:
  enum class Mode { FloorDistance, Height, KnownLength };
  Q_ENUM(Mode)

  struct Measurement {
    Mode mode = Mode::FloorDistance;
    QPointF a, b;  // the first click; the second (a height's: moved onto the vertical)
    QString label;
  };

  explicit RulerTool(QObject* parent = nullptr);

  void setMode(Mode mode);
  Mode mode() const { return mode_; }
  bool hasFirstPoint() const { return first_.has_value(); }

  void addMeasurement(const Measurement& m);
  // Replaces the known length (one at most), drawn until cleared.
  void setKnownLength(const std::optional<Measurement>& m);
  const std::optional<Measurement>& knownLength() const { return known_; }
  QVector<Measurement> measurements() const { return measurements_; }
  void clearMeasurements();
  // The horizon across the picture; empty: none drawn.
  void setHorizon(const std::optional<QLineF>& horizon);
  std::optional<QLineF> horizon() const { return horizon_; }

  void setImageSize(const QSize& size) override;
  void mousePress(const CameraToolEvent& event) override;
  void mouseMove(const CameraToolEvent& event) override;
  bool keyPress(QKeyEvent* event) override;
  void paint(QPainter& painter, const CameraView& view) const override;

 signals:
  // The second click of a pair: the caller measures and adds the result.
  void pointsPicked(vigil::widgets::RulerTool::Mode mode, const QPointF& a, const QPointF& b);
  void measurementsChanged();

 private:
  void drawMeasurement(QPainter& painter, const CameraView& view, const Measurement& m) const;

  Mode mode_ = Mode::FloorDistance;
  QSize imageSize_;
  std::optional<QPointF> first_;
  QPointF hover_;
  QVector<Measurement> measurements_;
  std::optional<Measurement> known_;
  std::optional<QLineF> horizon_;
};

}  // namespace vigil::widgets
