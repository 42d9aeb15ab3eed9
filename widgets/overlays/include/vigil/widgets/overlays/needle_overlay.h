#pragma once
// Needles of a normal map over the camera picture: on a regular grid of the screen, one
// short line per valid pixel of the map pointing along its (N_x, N_y) image-plane
// component (N_y = 0 with two lights), as long as that component is large, so a flat
// surface facing the camera shows dots and a rounded one shows needles leaning outwards.
// The map is what the engine computed for a region; this only draws it.

#include "vigil/photometric/normal_map.h"
#include "vigil/widgets/camera/camera_overlay.h"

#include <QColor>
#include <QPoint>

namespace vigil::widgets {

class NeedleOverlay : public CameraOverlay {
  Q_OBJECT

 public:
  // Grid spacing on screen (widget pixels); a needle at full tilt is 0.9 × this long.
  static constexpr int kSpacing = 14;

  explicit NeedleOverlay(QObject* parent = nullptr) : CameraOverlay(parent) {}

  // `map` covers the image rectangle starting at `origin` (image pixels). Shared, not copied.
  void setNormalMap(const vigil::NormalMap& map, const QPoint& origin);
  void clear();
  bool hasContent() const override { return !map_.mask.empty(); }
  void paint(QPainter& painter, const CameraView& view) const override;

  QRect imageRect() const;  // the map's rectangle in image pixels (empty: none)

  static QColor colour() { return {0x4d, 0xd0, 0xe1}; }

 private:
  vigil::NormalMap map_;
  QPoint origin_;
};

}  // namespace vigil::widgets
