#pragma once
// A 3D view of a point cloud and its planes, drawn by VTK (its Qt-free modules): Debian's
// VTK 9.1 builds its own Qt widget for Qt 5 only, so VTK renders off-screen (its own OpenGL
// context on the X display, Mesa under Xvfb) and the widget paints the picture. (Rendering
// through vtkGenericOpenGLRenderWindow into a QOpenGLWidget was tried first: under Xvfb's
// Mesa the blit into Qt's framebuffer left it unwritten.) VTK stays behind this header (only
// cloud_view_3d.cpp includes it). Without an X display (the offscreen platform) it says so
// instead of drawing.
//
// It draws what it is given (CloudScene: points with their colours, outlines, arrows, the
// camera's frustum) and computes nothing. Mouse: left drag rotates, right or middle drag
// pans, the wheel zooms; views from the camera, the top and the front. While dragging it
// draws at most `reducedPoints` points so that the view keeps up on software OpenGL.

#include "vigil/widgets/depth/cloud_scene.h"

#include <QImage>
#include <QWidget>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace vigil::widgets {

// Camera: from the sensor's centre; AlongCamera: in the sensor's direction, moved to fit the
// scene (a small region far away fills the view).
enum class CloudViewpoint { Camera, Top, Front, AlongCamera };

class CloudView3D : public QWidget {
  Q_OBJECT

 public:
  explicit CloudView3D(QWidget* parent = nullptr);
  ~CloudView3D() override;

  void setScene(const CloudScene& scene);
  // Looks at the whole scene from that side; keeps the scene.
  void setViewpoint(CloudViewpoint viewpoint);
  CloudViewpoint viewpoint() const { return viewpoint_; }
  // Turns the view about the scene's centre (degrees), as a left drag does.
  void rotate(double azimuthDeg, double elevationDeg);
  // True while the user drags: fewer points are drawn.
  void setInteracting(bool on);
  bool interacting() const { return interacting_; }
  void setReducedPoints(int count);
  // Points drawn in the last frame.
  int drawnPoints() const { return drawnPoints_; }
  // False without an X display to render on (then it shows a message instead).
  bool renderingAvailable() const { return available_; }
  // Renders now (if anything changed) and returns the picture, as painted.
  QImage renderedImage();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  struct Vtk;
  std::unique_ptr<Vtk> vtk_;
  CloudViewpoint viewpoint_ = CloudViewpoint::Camera;
  bool interacting_ = false;
  bool available_ = false;
  bool dirty_ = true;
  QImage image_;
  int drawnPoints_ = 0;
  QPoint lastMouse_;
  Qt::MouseButton dragButton_ = Qt::NoButton;
};

}  // namespace vigil::widgets
