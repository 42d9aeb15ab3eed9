#pragma once
// The vanishing points the engine found in a frame, over the camera picture: each VP's
// support lines in its own colour, the finite VPs as rings (a VP outside the picture is
// marked by an arrow at the picture's edge), and the horizon through the horizontal VPs
// (tracks, horizontal, other; never the vertical one). One VP can be highlighted: its lines
// drawn bolder, every other line faint.

#include "vigil/vp/vp_detector.h"
#include "vigil/widgets/camera/camera_overlay.h"

#include <QColor>
#include <QFont>
#include <QImage>
#include <QLineF>
#include <QString>
#include <optional>

namespace vigil::widgets {

class VpOverlay : public CameraOverlay {
  Q_OBJECT

 public:
  explicit VpOverlay(QObject* parent = nullptr) : CameraOverlay(parent) {}

  void setResult(const vigil::VpResult& result);
  void clear();
  // Highlights VP number `index` (-1: none, every VP alike).
  void setHighlighted(int index);
  int highlighted() const { return highlighted_; }
  bool hasContent() const override { return hasResult_; }
  const vigil::VpResult& result() const { return result_; }
  void paint(QPainter& painter, const CameraView& view) const override;

  // The colour of VP number `index` (strongest first) and its lines.
  static QColor colourFor(int index);
  // The horizon in image pixels, as a point and a direction: through the first two
  // non-vertical VPs (a VP at infinity gives the direction). None with fewer than two, or
  // with two at infinity.
  std::optional<QLineF> horizon() const;

 private:
  // The lines are drawn once into a transparent layer of the view's size and the layer is
  // blended on every frame: a few hundred antialiased support lines cost tens of ms to
  // draw, far too much for every frame of the live picture. Drawn again when the result,
  // the view's size, the picture's place (zoom, pan), the font or the label's language
  // changes.
  void paintLines(QPainter& painter, const CameraView& view) const;

  vigil::VpResult result_;
  bool hasResult_ = false;
  int highlighted_ = -1;
  mutable QImage layer_;
  mutable QRectF layerPicture_;
  mutable QFont layerFont_;
  mutable QString layerLabel_;
  mutable bool layerValid_ = false;
};

}  // namespace vigil::widgets
