#include "vigil/widgets/tools/roi_tool.h"

#include "vigil/widgets/camera/camera_view.h"

#include <QKeyEvent>
#include <QPainter>
#include <QUndoCommand>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

namespace vigil::widgets {

const SettingsEntry<QSize> RoiTool::settingsRoiSize(
    QStringLiteral("widgets/roiTool/%1/size"), QSize(),
    QStringLiteral("Width and height (image pixels) of the last region drawn on the camera; "
                   "a single click places a region of this size."));

// One ROI change, undoable. Consecutive nudges merge into one step.
class RoiCommand : public QUndoCommand {
 public:
  RoiCommand(RoiTool* tool, QRect before, QRect after, const QString& text, int mergeId)
      : QUndoCommand(text), tool_(tool), before_(before), after_(after), id_(mergeId) {}
  void redo() override { tool_->apply(after_); }
  void undo() override { tool_->apply(before_); }
  int id() const override { return id_; }
  bool mergeWith(const QUndoCommand* other) override {
    if (other->id() != id_) return false;
    after_ = static_cast<const RoiCommand*>(other)->after_;
    return true;
  }

 private:
  RoiTool* tool_;
  QRect before_, after_;
  int id_;
};

namespace {
constexpr int kNudgeMergeId = 1;
}  // namespace

RoiTool::RoiTool(CameraView* view, QObject* parent)
    : CameraTool(parent ? parent : view), view_(view), undo_(new QUndoStack(this)) {
  if (view_) view_->setTool(this);
}

QSize RoiTool::rememberedSize() const {
  const QSize size = settingsRoiSize.value(cameraId_);
  return size.isValid() && !size.isEmpty() ? size : QSize();
}

void RoiTool::setImageSize(const QSize& size) {
  if (size == imageSize_) return;
  imageSize_ = size;
  if (size.isEmpty()) return;  // keep the region while the camera is away
  cancelDrag();
  if (!roi_.isNull()) {
    const QRect fitted = clamped(roi_, size);
    if (fitted != roi_) apply(fitted);  // a new frame size is not an operator's edit
  }
}

QRect RoiTool::clamped(const QRect& rect, const QSize& size) {
  if (rect.isNull()) return {};
  QRect r = rect.normalized();
  if (size.isEmpty()) return r;
  const int w = std::clamp(r.width(), std::min(kMinSize, size.width()), size.width());
  const int h = std::clamp(r.height(), std::min(kMinSize, size.height()), size.height());
  const int x = std::clamp(r.x(), 0, size.width() - w);
  const int y = std::clamp(r.y(), 0, size.height() - h);
  return {x, y, w, h};
}

void RoiTool::setRoi(const QRect& imageRect) {
  const QRect rect = clamped(imageRect, imageSize_);
  commit(rect, rect.isNull() ? tr("Clear region") : tr("Set region"));
}

void RoiTool::apply(const QRect& rect) {
  if (rect == roi_) return;
  roi_ = rect;
  emit overlayChanged();
  emit roiChanged(roi_);
}

void RoiTool::commit(const QRect& rect, const QString& text, int mergeId) {
  if (rect == roi_) {
    emit overlayChanged();
    return;
  }
  undo_->push(new RoiCommand(this, roi_, rect, text, mergeId));
  if (rect.isNull())
    emit messageEmitted(tr("Region cleared"));
  else
    emit messageEmitted(tr("Region %1 × %2 at (%3, %4)")
                            .arg(rect.width())
                            .arg(rect.height())
                            .arg(rect.x())
                            .arg(rect.y()));
}

QRectF RoiTool::toWidget(const QRectF& imageRect) const {
  return view_ ? view_->imageToWidget(imageRect) : imageRect;
}

int RoiTool::handleAt(const QPointF& widgetPos) const {
  if (roi_.isNull()) return 0;
  const QRectF r = toWidget(QRectF(roi_));
  const auto near = [](double a, double b) { return std::abs(a - b) <= kHandleRadius; };
  const bool inX = widgetPos.x() >= r.left() - kHandleRadius &&
                   widgetPos.x() <= r.right() + kHandleRadius;
  const bool inY = widgetPos.y() >= r.top() - kHandleRadius &&
                   widgetPos.y() <= r.bottom() + kHandleRadius;
  if (!inX || !inY) return 0;
  int edges = 0;
  if (near(widgetPos.x(), r.left())) edges |= Left;
  else if (near(widgetPos.x(), r.right())) edges |= Right;
  if (near(widgetPos.y(), r.top())) edges |= Top;
  else if (near(widgetPos.y(), r.bottom())) edges |= Bottom;
  // Handles sit at the corners and at the middle of each side.
  const bool cornerOrMidX =
      (edges & (Left | Right)) != 0 || near(widgetPos.x(), r.center().x());
  const bool cornerOrMidY =
      (edges & (Top | Bottom)) != 0 || near(widgetPos.y(), r.center().y());
  if (edges == 0 || !cornerOrMidX || !cornerOrMidY) return 0;
  return edges;
}

QRect RoiTool::rectFromCorners(const QPointF& a, const QPointF& b) const {
  auto limit = [this](double v, int extent) {
    return imageSize_.isEmpty() ? v : std::clamp(v, 0.0, double(extent));
  };
  const int x0 = qRound(limit(std::min(a.x(), b.x()), imageSize_.width()));
  const int x1 = qRound(limit(std::max(a.x(), b.x()), imageSize_.width()));
  const int y0 = qRound(limit(std::min(a.y(), b.y()), imageSize_.height()));
  const int y1 = qRound(limit(std::max(a.y(), b.y()), imageSize_.height()));
  return clamped(QRect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0)), imageSize_);
}

QRect RoiTool::resized(const QPointF& p) const {
  int l = atPress_.x(), r = atPress_.x() + atPress_.width();
  int t = atPress_.y(), b = atPress_.y() + atPress_.height();
  const int W = imageSize_.isEmpty() ? 1 << 30 : imageSize_.width();
  const int H = imageSize_.isEmpty() ? 1 << 30 : imageSize_.height();
  const int x = std::clamp(qRound(p.x()), 0, W), y = std::clamp(qRound(p.y()), 0, H);
  if (handle_ & Left) l = std::min(x, r - kMinSize);
  if (handle_ & Right) r = std::max(x, l + kMinSize);
  if (handle_ & Top) t = std::min(y, b - kMinSize);
  if (handle_ & Bottom) b = std::max(y, t + kMinSize);
  return clamped(QRect(QPoint(l, t), QPoint(r - 1, b - 1)), imageSize_);
}

void RoiTool::mousePress(const CameraToolEvent& event) {
  if (event.button != Qt::LeftButton) return;
  pressWidget_ = event.widgetPos;
  pressImage_ = event.imagePos;
  atPress_ = roi_;
  preview_ = roi_;
  movedFar_ = false;
  handle_ = handleAt(event.widgetPos);
  if (handle_ != 0)
    mode_ = Mode::Resizing;
  else if (!roi_.isNull() && QRectF(roi_).contains(event.imagePos))
    mode_ = Mode::Moving;
  else
    mode_ = Mode::Pressed;
}

void RoiTool::mouseMove(const CameraToolEvent& event) {
  if (mode_ == Mode::Idle || !(event.buttons & Qt::LeftButton)) return;
  const QPointF moved = event.widgetPos - pressWidget_;
  movedFar_ = movedFar_ || std::abs(moved.x()) + std::abs(moved.y()) >= kClickDistance;
  if (!movedFar_) return;
  switch (mode_) {
    case Mode::Pressed:
      mode_ = Mode::Drawing;
      [[fallthrough]];
    case Mode::Drawing:
      preview_ = rectFromCorners(pressImage_, event.imagePos);
      break;
    case Mode::Moving: {
      const QPointF d = event.imagePos - pressImage_;
      preview_ = clamped(atPress_.translated(qRound(d.x()), qRound(d.y())), imageSize_);
      break;
    }
    case Mode::Resizing:
      preview_ = resized(event.imagePos);
      break;
    case Mode::Idle:
      return;
  }
  emit overlayChanged();
}

void RoiTool::mouseRelease(const CameraToolEvent& event) {
  if (event.button != Qt::LeftButton || mode_ == Mode::Idle) return;
  // A click inside the region (or on a handle) places a new one too.
  const Mode mode = movedFar_ ? mode_ : Mode::Pressed;
  mode_ = Mode::Idle;
  switch (mode) {
    case Mode::Pressed: {
      const QSize size = rememberedSize();
      if (!size.isValid()) {
        emit messageEmitted(
            tr("Drag to draw a region first; a click then places one of the same size"));
        return;
      }
      const QRect placed(qRound(event.imagePos.x() - size.width() / 2.0),
                         qRound(event.imagePos.y() - size.height() / 2.0), size.width(),
                         size.height());
      commit(clamped(placed, imageSize_), tr("Place region"));
      return;
    }
    case Mode::Drawing:
      preview_ = rectFromCorners(pressImage_, event.imagePos);
      settingsRoiSize.setValue(preview_.size(), cameraId_);
      commit(preview_, tr("Draw region"));
      return;
    case Mode::Moving:
      commit(preview_, tr("Move region"));
      return;
    case Mode::Resizing:
      preview_ = resized(event.imagePos);
      settingsRoiSize.setValue(preview_.size(), cameraId_);
      commit(preview_, tr("Resize region"));
      return;
    case Mode::Idle:
      return;
  }
}

void RoiTool::cancelDrag() {
  if (mode_ == Mode::Idle) return;
  const bool wasDragging = dragging();
  mode_ = Mode::Idle;
  preview_ = roi_;
  if (wasDragging) {
    emit overlayChanged();
    emit messageEmitted(tr("Region change cancelled"));
  }
}

bool RoiTool::keyPress(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape) {
    if (mode_ == Mode::Idle) return false;
    cancelDrag();
    return true;
  }
  if (event->matches(QKeySequence::Undo)) {
    if (dragging()) cancelDrag();
    undo_->undo();
    return true;
  }
  if (event->matches(QKeySequence::Redo)) {
    if (dragging()) cancelDrag();
    undo_->redo();
    return true;
  }
  if (roi_.isNull() || dragging()) return false;
  const int step = (event->modifiers() & Qt::ShiftModifier) ? 10 : 1;
  QPoint d;
  switch (event->key()) {
    case Qt::Key_Left: d = {-step, 0}; break;
    case Qt::Key_Right: d = {step, 0}; break;
    case Qt::Key_Up: d = {0, -step}; break;
    case Qt::Key_Down: d = {0, step}; break;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
      commit(QRect(), tr("Clear region"));
      return true;
    default: return false;
  }
  commit(clamped(roi_.translated(d), imageSize_), tr("Nudge region"), kNudgeMergeId);
  return true;
}

void RoiTool::paint(QPainter& painter, const CameraView& view) const {
  const QRect shown = shownRect();
  if (shown.isNull() || imageSize_.isEmpty()) return;
  const QRectF r = view.imageToWidget(QRectF(shown));
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(QColor(0, 0, 0, 200), 3));
  painter.drawRect(r);
  const QColor accent = dragging() ? QColor(0x4f, 0xc3, 0xf7) : QColor(0xff, 0xd5, 0x4f);
  painter.setPen(QPen(accent, 1.5, dragging() ? Qt::DashLine : Qt::SolidLine));
  painter.drawRect(r);

  painter.setPen(QPen(Qt::black, 1));
  painter.setBrush(accent);
  const double s = 7;
  for (const double x : {r.left(), r.center().x(), r.right()})
    for (const double y : {r.top(), r.center().y(), r.bottom()}) {
      if (x == r.center().x() && y == r.center().y()) continue;
      painter.drawRect(QRectF(x - s / 2, y - s / 2, s, s));
    }

  const QString label = QStringLiteral("%1 × %2").arg(shown.width()).arg(shown.height());
  const QRectF box = painter.fontMetrics().boundingRect(label).adjusted(-4, -2, 4, 2);
  QRectF at(r.left(), r.top() - box.height() - 5, box.width(), box.height());
  if (at.top() < 0) at.moveTop(r.bottom() + 5);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(0, 0, 0, 170));
  painter.drawRect(at);
  painter.setPen(accent);
  painter.drawText(at, Qt::AlignCenter, label);
}

}  // namespace vigil::widgets
