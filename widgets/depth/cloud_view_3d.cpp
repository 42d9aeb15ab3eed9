// The one translation unit that includes VTK (its headers are many and Qt 5 leaks in through
// its Qt module, which is never used here).
#include "vigil/widgets/depth/cloud_view_3d.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkRenderWindow.h>
#include <vtkGlyph3D.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkImageData.h>
#include <vtkWindowToImageFilter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <QMouseEvent>
#include <QGuiApplication>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace vigil::widgets {
namespace {

// Points (one of every `stride`, at a jittered place so that a pattern in the cloud does not
// alias with the stride) as one poly-vertex cloud with per-point colours.
void fillCloud(vtkPolyData* data, const CloudScene& scene, int stride) {
  const auto n = static_cast<vtkIdType>(scene.points.size());
  const vtkIdType count = n == 0 ? 0 : (n + stride - 1) / stride;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(count);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(count);
  const bool coloured = scene.colours.size() == scene.points.size();
  for (vtkIdType k = 0; k < count; ++k) {
    const auto jitter = static_cast<vtkIdType>(((static_cast<std::uint64_t>(k) * 2654435761u) >> 16) % stride);
    const vtkIdType i = std::min(n - 1, k * stride + jitter);
    const CloudScene::Point& p = scene.points[static_cast<std::size_t>(i)];
    points->SetPoint(k, p[0], p[1], p[2]);
    const std::array<std::uint8_t, 3> c = coloured ? scene.colours[static_cast<std::size_t>(i)]
                                                   : std::array<std::uint8_t, 3>{200, 200, 200};
    colours->SetTypedTuple(k, c.data());
  }
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(2);
  offsets->SetValue(0, 0);
  offsets->SetValue(1, count);
  connectivity->SetNumberOfValues(count);
  for (vtkIdType k = 0; k < count; ++k) connectivity->SetValue(k, k);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  data->Initialize();
  data->SetPoints(points);
  data->SetVerts(verts);
  data->GetPointData()->SetScalars(colours);
}

void addLine(vtkPoints* points, vtkCellArray* cells, vtkUnsignedCharArray* colours, const CloudScene::Point& a,
             const CloudScene::Point& b, const QColor& colour) {
  const vtkIdType i = points->InsertNextPoint(a[0], a[1], a[2]);
  const vtkIdType j = points->InsertNextPoint(b[0], b[1], b[2]);
  const unsigned char c[3] = {static_cast<unsigned char>(colour.red()), static_cast<unsigned char>(colour.green()),
                              static_cast<unsigned char>(colour.blue())};
  colours->InsertNextTypedTuple(c);
  colours->InsertNextTypedTuple(c);
  const vtkIdType ids[2] = {i, j};
  cells->InsertNextCell(2, ids);
}

}  // namespace

struct CloudView3D::Vtk {
  vtkSmartPointer<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyData> full, reduced, lines, arrows;
  vtkNew<vtkPolyDataMapper> fullMapper, reducedMapper, lineMapper, arrowMapper;
  vtkNew<vtkActor> fullActor, reducedActor, lineActor, arrowActor;
  vtkNew<vtkArrowSource> arrowShape;
  vtkNew<vtkGlyph3D> glyphs;
  vtkNew<vtkWindowToImageFilter> grab;
  CloudScene scene;
  int reducedTarget = 60000;
  int fullCount = 0, reducedCount = 0;
  double bounds[6] = {-1, 1, -1, 1, -3, -1};
};

CloudView3D::CloudView3D(QWidget* parent) : QWidget(parent), vtk_(std::make_unique<Vtk>()) {
  setMinimumSize(240, 180);
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
  Vtk& v = *vtk_;
  // VTK's render window is an X one: only on an X display (else VTK aborts).
  available_ = QGuiApplication::platformName() == QLatin1String("xcb");
  if (available_) {
    v.window = vtkSmartPointer<vtkRenderWindow>::New();
    v.window->SetOffScreenRendering(1);
    v.window->SetMultiSamples(0);  // VTK asks for 8 by default: 8 times the work for Mesa's software renderer
    v.window->AddRenderer(v.renderer);
    v.grab->SetInput(v.window);
    v.grab->SetInputBufferTypeToRGB();
    v.grab->ReadFrontBufferOff();
  }
  v.renderer->SetBackground(0.08, 0.09, 0.11);
  v.fullMapper->SetInputData(v.full);
  v.reducedMapper->SetInputData(v.reduced);
  v.fullActor->SetMapper(v.fullMapper);
  v.reducedActor->SetMapper(v.reducedMapper);
  v.fullActor->GetProperty()->SetPointSize(2);
  v.reducedActor->GetProperty()->SetPointSize(3);
  v.reducedActor->SetVisibility(false);
  v.lineMapper->SetInputData(v.lines);
  v.lineActor->SetMapper(v.lineMapper);
  v.lineActor->GetProperty()->SetLineWidth(2);
  v.glyphs->SetSourceConnection(v.arrowShape->GetOutputPort());
  v.glyphs->SetInputData(v.arrows);
  v.glyphs->SetVectorModeToUseVector();
  v.glyphs->SetScaleModeToScaleByVector();
  v.glyphs->SetColorModeToColorByScalar();
  v.glyphs->OrientOn();
  v.arrowMapper->SetInputConnection(v.glyphs->GetOutputPort());
  v.arrowActor->SetMapper(v.arrowMapper);
  for (vtkActor* a : {v.fullActor.Get(), v.reducedActor.Get(), v.lineActor.Get(), v.arrowActor.Get()})
    v.renderer->AddActor(a);
  setViewpoint(CloudViewpoint::Camera);
}

CloudView3D::~CloudView3D() {
  if (vtk_->window) vtk_->window->Finalize();
}

void CloudView3D::setScene(const CloudScene& scene) {
  Vtk& v = *vtk_;
  v.scene = scene;
  fillCloud(v.full, scene, 1);
  v.fullCount = static_cast<int>(scene.points.size());
  const int stride = std::max(1, (v.fullCount + v.reducedTarget - 1) / v.reducedTarget);
  fillCloud(v.reduced, scene, stride);
  v.reducedCount = static_cast<int>(v.reduced->GetNumberOfPoints());
  // Outlines and the frustum as coloured line segments.
  vtkNew<vtkPoints> linePoints;
  vtkNew<vtkCellArray> lineCells;
  vtkNew<vtkUnsignedCharArray> lineColours;
  lineColours->SetNumberOfComponents(3);
  for (const CloudScene::Polyline& line : scene.outlines) {
    const std::size_t n = line.points.size();
    for (std::size_t i = 0; i + 1 < n + (line.closed && n > 2 ? 1 : 0); ++i)
      addLine(linePoints, lineCells, lineColours, line.points[i], line.points[(i + 1) % n], line.colour);
  }
  if (scene.frustum.size() == 5) {
    const QColor frustum(250, 250, 250);
    for (int k = 1; k <= 4; ++k) {
      addLine(linePoints, lineCells, lineColours, scene.frustum[0], scene.frustum[k], frustum);
      addLine(linePoints, lineCells, lineColours, scene.frustum[k], scene.frustum[k % 4 + 1], frustum);
    }
  }
  v.lines->Initialize();
  v.lines->SetPoints(linePoints);
  v.lines->SetLines(lineCells);
  v.lines->GetPointData()->SetScalars(lineColours);
  // Arrows: a glyph per origin, scaled by its vector.
  vtkNew<vtkPoints> origins;
  vtkNew<vtkFloatArray> vectors;
  vectors->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedCharArray> arrowColours;
  arrowColours->SetNumberOfComponents(3);
  for (const CloudScene::Arrow& a : scene.arrows) {
    origins->InsertNextPoint(a.origin[0], a.origin[1], a.origin[2]);
    const float d[3] = {a.direction[0] * a.length, a.direction[1] * a.length, a.direction[2] * a.length};
    vectors->InsertNextTypedTuple(d);
    const unsigned char c[3] = {static_cast<unsigned char>(a.colour.red()), static_cast<unsigned char>(a.colour.green()),
                                static_cast<unsigned char>(a.colour.blue())};
    arrowColours->InsertNextTypedTuple(c);
  }
  v.arrows->Initialize();
  v.arrows->SetPoints(origins);
  v.arrows->GetPointData()->SetVectors(vectors);
  v.arrows->GetPointData()->SetScalars(arrowColours);
  v.arrowActor->SetVisibility(!scene.arrows.empty());
  if (v.fullCount > 0) v.full->GetBounds(v.bounds);
  for (const CloudScene::Point& p : scene.frustum)  // the camera is part of the picture
    for (int a = 0; a < 3; ++a)
      v.bounds[2 * a] = std::min<double>(v.bounds[2 * a], p[a]), v.bounds[2 * a + 1] = std::max<double>(v.bounds[2 * a + 1], p[a]);
  setViewpoint(viewpoint_);
}

void CloudView3D::setViewpoint(CloudViewpoint viewpoint) {
  viewpoint_ = viewpoint;
  Vtk& v = *vtk_;
  vtkCamera* camera = v.renderer->GetActiveCamera();
  const double centre[3] = {(v.bounds[0] + v.bounds[1]) / 2, (v.bounds[2] + v.bounds[3]) / 2,
                            (v.bounds[4] + v.bounds[5]) / 2};
  switch (viewpoint) {
    case CloudViewpoint::Camera:  // from the sensor, along its optical axis (-z)
      camera->SetPosition(0, 0, 0);
      camera->SetFocalPoint(0, 0, -1);
      camera->SetViewUp(0, 1, 0);
      camera->SetViewAngle(45);
      break;
    case CloudViewpoint::Top:  // from above (+y), the sensor at the bottom of the picture
      camera->SetPosition(centre[0], centre[1] + 1, centre[2]);
      camera->SetFocalPoint(centre[0], centre[1], centre[2]);
      camera->SetViewUp(0, 0, -1);
      break;
    case CloudViewpoint::Front:  // from the side (+x), square to the optical axis
      camera->SetPosition(centre[0] + 1, centre[1], centre[2]);
      camera->SetFocalPoint(centre[0], centre[1], centre[2]);
      camera->SetViewUp(0, 1, 0);
      break;
    case CloudViewpoint::AlongCamera:  // the sensor's direction (-z), the scene filling the view
      camera->SetPosition(centre[0], centre[1], centre[2] + 1);
      camera->SetFocalPoint(centre[0], centre[1], centre[2]);
      camera->SetViewUp(0, 1, 0);
      camera->SetViewAngle(30);
      break;
  }
  if (viewpoint != CloudViewpoint::Camera) v.renderer->ResetCamera(v.bounds);
  v.renderer->ResetCameraClippingRange(v.bounds);
  dirty_ = true;
  update();
}

void CloudView3D::rotate(double azimuthDeg, double elevationDeg) {
  Vtk& v = *vtk_;
  vtkCamera* camera = v.renderer->GetActiveCamera();
  if (viewpoint_ == CloudViewpoint::Camera) {
    // Turn about the scene's centre, not the sensor.
    camera->SetFocalPoint((v.bounds[0] + v.bounds[1]) / 2, (v.bounds[2] + v.bounds[3]) / 2,
                          (v.bounds[4] + v.bounds[5]) / 2);
  }
  camera->Azimuth(azimuthDeg);
  camera->Elevation(elevationDeg);
  camera->OrthogonalizeViewUp();
  v.renderer->ResetCameraClippingRange(v.bounds);
  dirty_ = true;
  update();
}

void CloudView3D::setInteracting(bool on) {
  interacting_ = on;
  dirty_ = true;
  update();
}

void CloudView3D::setReducedPoints(int count) {
  vtk_->reducedTarget = std::max(1000, count);
  setScene(vtk_->scene);
}

QImage CloudView3D::renderedImage() {
  if (!available_) {
    drawnPoints_ = 0;
    return {};
  }
  if (!dirty_ && image_.size() == size() * devicePixelRatioF()) return image_;
  Vtk& v = *vtk_;
  const bool reduced = interacting_ && v.reducedCount < v.fullCount;
  v.fullActor->SetVisibility(!reduced);
  v.reducedActor->SetVisibility(reduced);
  drawnPoints_ = reduced ? v.reducedCount : v.fullCount;
  const qreal ratio = devicePixelRatioF();
  const int w = std::max(1, static_cast<int>(width() * ratio)), h = std::max(1, static_cast<int>(height() * ratio));
  v.window->SetSize(w, h);
  v.window->Render();
  v.grab->Modified();
  v.grab->Update();
  vtkImageData* picture = v.grab->GetOutput();
  int dims[3];
  picture->GetDimensions(dims);
  QImage image(dims[0], dims[1], QImage::Format_RGB888);
  const auto* rgb = static_cast<const unsigned char*>(picture->GetScalarPointer());
  // VTK's rows run bottom to top.
  for (int y = 0; y < dims[1]; ++y)
    std::copy(rgb + static_cast<std::size_t>(dims[1] - 1 - y) * dims[0] * 3,
              rgb + static_cast<std::size_t>(dims[1] - y) * dims[0] * 3, image.scanLine(y));
  image.setDevicePixelRatio(ratio);
  image_ = image;
  dirty_ = false;
  return image_;
}

void CloudView3D::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  if (!available_) {
    painter.fillRect(rect(), QColor(20, 23, 28));
    painter.setPen(Qt::white);
    painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                     tr("The 3D view needs an X display with OpenGL."));
    return;
  }
  painter.drawImage(QPoint(0, 0), renderedImage());
}

void CloudView3D::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->position().toPoint();
  dragButton_ = event->button();
  setInteracting(true);
}

void CloudView3D::mouseMoveEvent(QMouseEvent* event) {
  if (dragButton_ == Qt::NoButton) return;
  const QPoint p = event->position().toPoint();
  const QPoint delta = p - lastMouse_;
  lastMouse_ = p;
  if (dragButton_ == Qt::LeftButton) {
    rotate(-0.4 * delta.x(), 0.4 * delta.y());
    return;
  }
  // Pan: move the camera and its focal point in the view plane by the mouse's distance at
  // the focal point's depth.
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  double position[3], focal[3], up[3], forward[3], right[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  for (int i = 0; i < 3; ++i) forward[i] = focal[i] - position[i];
  const double distance = std::sqrt(forward[0] * forward[0] + forward[1] * forward[1] + forward[2] * forward[2]);
  right[0] = forward[1] * up[2] - forward[2] * up[1];
  right[1] = forward[2] * up[0] - forward[0] * up[2];
  right[2] = forward[0] * up[1] - forward[1] * up[0];
  const double norm = std::sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
  const double perPixel = 2.0 * distance * std::tan(camera->GetViewAngle() * M_PI / 360.0) / std::max(1, height());
  for (int i = 0; i < 3; ++i) {
    const double shift = (-delta.x() * right[i] / std::max(norm, 1e-12) + delta.y() * up[i]) * perPixel;
    position[i] += shift, focal[i] += shift;
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  vtk_->renderer->ResetCameraClippingRange(vtk_->bounds);
  dirty_ = true;
  update();
}

void CloudView3D::mouseReleaseEvent(QMouseEvent*) {
  dragButton_ = Qt::NoButton;
  setInteracting(false);
}

void CloudView3D::wheelEvent(QWheelEvent* event) {
  vtk_->renderer->GetActiveCamera()->Dolly(std::pow(1.1, event->angleDelta().y() / 120.0));
  vtk_->renderer->ResetCameraClippingRange(vtk_->bounds);
  dirty_ = true;
  update();
}

}  // namespace vigil::widgets
