#pragma once
// The fuzzy C-means clusters of a frame (engine/segment) over the camera picture: every
// pixel tinted with its cluster's display colour (half transparent, so the picture stays
// readable), and a small legend with each cluster's mean colour and share of the frame.

#include "vigil/segment/fuzzy_cmeans.h"
#include "vigil/widgets/camera/camera_overlay.h"

#include <QColor>
#include <QImage>
#include <QVector>

namespace vigil::widgets {

class ClusterOverlay : public CameraOverlay {
  Q_OBJECT

 public:
  explicit ClusterOverlay(QObject* parent = nullptr) : CameraOverlay(parent) {}

  // `result.labels` must have the frame's size (CV_8U, cluster index per pixel).
  void setResult(const vigil::segment::FcmResult& result);
  void clear();
  bool hasContent() const override { return !tint_.isNull(); }
  void paint(QPainter& painter, const CameraView& view) const override;

  int clusterCount() const { return static_cast<int>(centres_.size()); }
  // The tint image (ARGB32, the labels' size), for tests.
  QImage tint() const { return tint_; }
  // The display colour of cluster `index` (distinct hues, not the cluster's mean colour,
  // which is often too close to its neighbours to tell apart).
  static QColor colourFor(int index);

 private:
  QImage tint_;
  QVector<QColor> centres_;  // mean colours (RGB)
  QVector<double> share_;
};

}  // namespace vigil::widgets
