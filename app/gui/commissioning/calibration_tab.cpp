#include "calibration_tab.h"

#include "station_document.h"
#include "still_picture.h"

#include "vigil/calib/vp_calibration.h"
#include "vigil/core/error.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/common/image_conversion.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace vigil::gui {

namespace {

using Mode = widgets::RulerTool::Mode;

// Tool coordinates are continuous (pixel i covers [i, i + 1)); the engine's pixel i is at i.
Eigen::Vector2d toEngine(const QPointF& p) { return {p.x() - 0.5, p.y() - 0.5}; }
QPointF toTool(const Eigen::Vector2d& p) { return {p.x() + 0.5, p.y() + 0.5}; }

QString number(double v, int digits) { return QLocale().toString(v, 'f', digits); }
QString metres(double v) { return CalibrationTab::tr("%1 m").arg(number(v, 2)); }

QString directionName(VpLabel label) {
  switch (label) {
    case VpLabel::Tracks: return CalibrationTab::tr("tracks");
    case VpLabel::Horizontal: return CalibrationTab::tr("horizontal");
    case VpLabel::Vertical: return CalibrationTab::tr("vertical");
    case VpLabel::Other: break;
  }
  return CalibrationTab::tr("other");
}

}  // namespace

CalibrationTab::CalibrationTab(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("calibrationTab"));
  view_ = new widgets::CameraView(this);
  ruler_ = new widgets::RulerTool(this);
  view_->setTool(ruler_);
  help_ = new QLabel(this);
  help_->setWordWrap(true);
  pictureButton_ = new QPushButton(this);

  vpGroup_ = new QGroupBox(this);
  vpList_ = new QListWidget(vpGroup_);
  vpList_->setObjectName(QStringLiteral("calibrationVps"));
  calibrateButton_ = new QPushButton(vpGroup_);
  result_ = new QLabel(vpGroup_);
  result_->setObjectName(QStringLiteral("calibrationResult"));
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  manualLabel_ = new QLabel(vpGroup_);
  manualLabelBox_ = new QComboBox(vpGroup_);
  for (VpLabel l : {VpLabel::Tracks, VpLabel::Horizontal, VpLabel::Vertical})
    manualLabelBox_->addItem(QString(), static_cast<int>(l));
  manualButton_ = new QPushButton(vpGroup_);
  auto* manualRow = new QHBoxLayout;
  manualRow->addWidget(manualLabel_);
  manualRow->addWidget(manualLabelBox_);
  manualRow->addWidget(manualButton_, 1);
  auto* vpLayout = new QVBoxLayout(vpGroup_);
  vpLayout->addWidget(vpList_);
  vpLayout->addLayout(manualRow);
  vpLayout->addWidget(calibrateButton_);
  vpLayout->addWidget(result_);

  scaleGroup_ = new QGroupBox(this);
  height_ = new QDoubleSpinBox(scaleGroup_);
  height_->setObjectName(QStringLiteral("cameraHeight"));
  height_->setRange(0.0, 50.0);
  height_->setDecimals(2);
  height_->setSingleStep(0.05);
  knownLength_ = new QDoubleSpinBox(scaleGroup_);
  knownLength_->setObjectName(QStringLiteral("knownLength"));
  knownLength_->setRange(0.01, 100.0);
  knownLength_->setDecimals(2);
  knownLength_->setValue(1.0);
  knownButton_ = new QPushButton(scaleGroup_);
  heightLabel_ = new QLabel(scaleGroup_);
  knownLabel_ = new QLabel(scaleGroup_);
  auto* scaleLayout = new QFormLayout(scaleGroup_);
  scaleLayout->addRow(heightLabel_, height_);
  scaleLayout->addRow(knownLabel_, knownLength_);
  scaleLayout->addRow(knownButton_);

  rulerGroup_ = new QGroupBox(this);
  modes_ = new QButtonGroup(this);
  floorMode_ = new QRadioButton(rulerGroup_);
  heightMode_ = new QRadioButton(rulerGroup_);
  knownMode_ = new QRadioButton(rulerGroup_);
  modes_->addButton(floorMode_, int(Mode::FloorDistance));
  modes_->addButton(heightMode_, int(Mode::Height));
  modes_->addButton(knownMode_, int(Mode::KnownLength));
  floorMode_->setChecked(true);
  clearButton_ = new QPushButton(rulerGroup_);
  measure_ = new QLabel(rulerGroup_);
  measure_->setObjectName(QStringLiteral("calibrationMeasure"));
  measure_->setWordWrap(true);
  auto* rulerLayout = new QVBoxLayout(rulerGroup_);
  rulerLayout->addWidget(floorMode_);
  rulerLayout->addWidget(heightMode_);
  rulerLayout->addWidget(knownMode_);
  rulerLayout->addWidget(clearButton_);
  rulerLayout->addWidget(measure_);

  acceptButton_ = new QPushButton(this);
  acceptButton_->setObjectName(QStringLiteral("acceptCalibration"));
  auto* side = new QVBoxLayout;
  side->addWidget(help_);
  side->addWidget(pictureButton_);
  side->addWidget(vpGroup_);
  side->addWidget(scaleGroup_);
  side->addWidget(rulerGroup_);
  side->addStretch(1);
  side->addWidget(acceptButton_);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(view_, 3);
  layout->addLayout(side, 1);

  connect(pictureButton_, &QPushButton::clicked, this, &CalibrationTab::takePicture);
  connect(calibrateButton_, &QPushButton::clicked, this, &CalibrationTab::calibrate);
  connect(manualButton_, &QPushButton::clicked, this, [this] {
    addManualVp(static_cast<VpLabel>(manualLabelBox_->currentData().toInt()));
  });
  connect(knownButton_, &QPushButton::clicked, this, &CalibrationTab::scaleFromKnownLength);
  connect(clearButton_, &QPushButton::clicked, this, &CalibrationTab::clearMeasurements);
  connect(acceptButton_, &QPushButton::clicked, this, &CalibrationTab::accept);
  connect(height_, &QDoubleSpinBox::valueChanged, this, [this] {
    showIntrinsics();
    remeasure();
  });
  connect(modes_, &QButtonGroup::idClicked, this, [this](int id) { ruler_->setMode(static_cast<Mode>(id)); });
  connect(ruler_, &widgets::RulerTool::pointsPicked, this, &CalibrationTab::picked);
  connect(ruler_, &widgets::CameraTool::messageEmitted, this, [this](const QString& m) { showMeasure(m); });
  retranslate();
}

void CalibrationTab::retranslate() {
  help_->setText(tr("Detect the vanishing points on the Vanishing points tab (or take a picture here), tick two or "
                    "three of orthogonal directions and calibrate. Then give the scale: the camera height, or "
                    "a known length on the floor. The ruler measures on the floor and upwards. A still at the camera's full "
                    "resolution (Open picture on the Vanishing points tab) gives a more precise focal length than a "
                    "live frame."));
  pictureButton_->setText(tr("Take &picture"));
  vpGroup_->setTitle(tr("Accepted vanishing points"));
  calibrateButton_->setText(tr("&Calibrate from the ticked points"));
  manualLabel_->setText(tr("Your lines' point as:"));
  for (int i = 0; i < manualLabelBox_->count(); ++i)
    manualLabelBox_->setItemText(i, directionName(static_cast<VpLabel>(manualLabelBox_->itemData(i).toInt())));
  manualButton_->setText(tr("Add to the &list"));
  manualButton_->setToolTip(tr("The point where the lines you drew on the Vanishing points tab meet, ticked instead of "
                               "the detection of that direction"));
  scaleGroup_->setTitle(tr("Metric scale"));
  heightLabel_->setText(tr("Camera &height above the floor:"));
  heightLabel_->setBuddy(height_);
  height_->setSuffix(tr(" m"));
  height_->setSpecialValueText(tr("unknown"));
  knownLabel_->setText(tr("&Known length on the floor:"));
  knownLabel_->setBuddy(knownLength_);
  knownLength_->setSuffix(tr(" m"));
  knownButton_->setText(tr("&Scale from the known length"));
  knownButton_->setToolTip(tr("Choose Known length below, click both ends of it on the floor, enter its metres"));
  rulerGroup_->setTitle(tr("Ruler"));
  floorMode_->setText(tr("&Floor distance (two floor points)"));
  heightMode_->setText(tr("H&eight (a floor point, then the point above it)"));
  knownMode_->setText(tr("Known &length (both ends on the floor)"));
  clearButton_->setText(tr("Clear &measurements"));
  acceptButton_->setText(tr("&Accept calibration"));
  acceptButton_->setToolTip(tr("Put this calibration into the camera's configuration (undoable until the station is saved)"));
  fillVpList({});
  showIntrinsics();
  remeasure();
}

void CalibrationTab::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void CalibrationTab::setStation(StationDocument* document, int camera) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  camera_ = camera;
  if (document_) {
    connect(document_, &StationDocument::cameraChanged, this, [this](int index) {
      // A calibration computed here and not accepted yet is not replaced by the stored one.
      if (index == camera_ && (fromDocument_ || !intrinsics_ || accepting_)) loadStored();
    });
    connect(document_, &StationDocument::reset, this, &CalibrationTab::loadStored);
  }
  loadStored();
}

void CalibrationTab::loadStored() {
  if (!document_ || camera_ < 0 || camera_ >= document_->cameraCount()) return;
  const std::optional<hw::CameraCalibration>& stored = document_->camera(camera_).calibration;
  if (!stored) {
    if (fromDocument_) intrinsics_.reset();
    fromDocument_ = false;
    showIntrinsics();
    return;
  }
  try {
    const hw::CameraCalibration c =
        hasPicture() ? stored->scaledTo(picture_.cols, picture_.rows) : *stored;
    intrinsics_ = Intrinsics{c.acceptedVps, c.focalPx, c.cx, c.cy, c.rotation, 0.0};
    fromDocument_ = true;
    if (c.heightM) height_->setValue(*c.heightM);
  } catch (const InputError& e) {
    intrinsics_.reset();
    fromDocument_ = false;
    showResult(tr("The stored calibration does not fit this picture: %1").arg(QString::fromStdString(e.what())), true);
    return;
  }
  showIntrinsics();
  remeasure();
}

void CalibrationTab::showLiveFrame(const QImage& frame) {
  latestFrame_ = frame;
  if (!hasPicture() && isVisible()) view_->setImage(frame);
}

void CalibrationTab::takePicture() {
  if (latestFrame_.isNull()) {
    showResult(tr("No live frame yet"), true);
    return;
  }
  const cv::Mat bgr = bgrCopy(latestFrame_);
  std::vector<VanishingPoint> none;
  setPicture(bgr, none);
}

void CalibrationTab::setPicture(const cv::Mat& bgr, const std::vector<VanishingPoint>& detected) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    showResult(tr("The picture must be an 8-bit colour image"), true);
    return;
  }
  const bool resized = !hasPicture() || bgr.size() != picture_.size();
  picture_ = bgr.clone();
  detected_ = detected;
  byHand_.assign(detected_.size(), false);
  view_->setImage(widgets::toQImage(picture_));
  picks_.clear();
  known_.reset();
  ruler_->clearMeasurements();
  if (resized && !fromDocument_) intrinsics_.reset();  // computed for another picture
  // The detector's best orthogonal pair ticked, as the simulated station is commissioned.
  std::vector<VanishingPoint> used;
  try {
    calibrateFromDetectedVps(detected_, picture_.cols, picture_.rows, &used);
  } catch (const InputError&) {
    used.clear();
  }
  fillVpList(used);
  if (fromDocument_) loadStored();
  showIntrinsics();
  remeasure();
}

void CalibrationTab::fillVpList(const std::vector<VanishingPoint>& preselected) {
  std::vector<bool> ticked;
  for (int i = 0; i < vpList_->count(); ++i) ticked.push_back(vpList_->item(i)->checkState() == Qt::Checked);
  const bool keep = preselected.empty() && static_cast<int>(ticked.size()) == static_cast<int>(detected_.size());
  vpList_->clear();
  for (std::size_t i = 0; i < detected_.size(); ++i) {
    const VanishingPoint& v = detected_[i];
    QString label = directionName(v.label);
    if (i < byHand_.size() && byHand_[i]) label = tr("%1 (your lines)").arg(label);
    auto* item = new QListWidgetItem(
        v.atInfinity() ? tr("%1: at infinity (no focal length from it)").arg(label)
                       : tr("%1 at (%2, %3)").arg(label, number(v.x, 1), number(v.y, 1)),
        vpList_);
    Qt::ItemFlags flags = Qt::ItemIsEnabled;
    if (!v.atInfinity()) flags |= Qt::ItemIsUserCheckable;
    item->setFlags(flags);
    bool on = keep && ticked[i];
    for (const VanishingPoint& u : preselected) on = on || (u.x == v.x && u.y == v.y && u.label == v.label);
    item->setCheckState(on && !v.atInfinity() ? Qt::Checked : Qt::Unchecked);
  }
  calibrateButton_->setEnabled(!detected_.empty());
  manualButton_->setEnabled(hasPicture() && manual_ && !manual_->atInfinity());
}

void CalibrationTab::setManualVp(const std::optional<VanishingPoint>& vp) {
  manual_ = vp;
  manualButton_->setEnabled(hasPicture() && manual_ && !manual_->atInfinity());
}

bool CalibrationTab::addManualVp(VpLabel label) {
  if (!hasPicture() || !manual_ || manual_->atInfinity()) {
    showResult(tr("No point of your lines: draw two or more lines on the Vanishing points tab that meet in the picture's plane"), true);
    return false;
  }
  std::vector<bool> ticked;
  for (int i = 0; i < vpList_->count(); ++i) ticked.push_back(vpList_->item(i)->checkState() == Qt::Checked);
  VanishingPoint v = *manual_;
  v.label = label;
  detected_.push_back(v);
  byHand_.resize(detected_.size() - 1, false);
  byHand_.push_back(true);
  ticked.push_back(true);
  // Ticked instead of the other points of that direction.
  for (std::size_t i = 0; i + 1 < detected_.size(); ++i)
    if (detected_[i].label == label) ticked[i] = false;
  fillVpList({});
  for (int i = 0; i < vpList_->count(); ++i)
    if (vpList_->item(i)->flags() & Qt::ItemIsUserCheckable)
      vpList_->item(i)->setCheckState(ticked[static_cast<std::size_t>(i)] ? Qt::Checked : Qt::Unchecked);
  return true;
}

bool CalibrationTab::calibrate() {
  if (!hasPicture()) {
    showResult(tr("No picture yet: detect the vanishing points first"), true);
    return false;
  }
  std::vector<VanishingPoint> accepted;
  for (int i = 0; i < vpList_->count(); ++i)
    if (vpList_->item(i)->checkState() == Qt::Checked) accepted.push_back(detected_[static_cast<std::size_t>(i)]);
  try {
    const AcceptedCalibration k = calibrateAcceptedVps(accepted, picture_.cols, picture_.rows);
    intrinsics_ = Intrinsics{accepted, k.calibration.focal, k.calibration.cx, k.calibration.cy, k.pose.cvFromWorld,
                             k.orthogonalityErrorDeg};
    fromDocument_ = false;
  } catch (const InputError& e) {
    showResult(tr("Refused: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  showIntrinsics();
  remeasure();
  return true;
}

std::optional<double> CalibrationTab::cameraHeight() const {
  return height_->value() > 0 ? std::optional<double>(height_->value()) : std::nullopt;
}

std::optional<FloorModel> CalibrationTab::floor() const {
  if (!intrinsics_ || !cameraHeight()) return std::nullopt;
  return FloorModel(intrinsics_->focal, intrinsics_->cx, intrinsics_->cy, intrinsics_->cvFromWorld, *cameraHeight());
}

void CalibrationTab::showIntrinsics() {
  acceptButton_->setEnabled(intrinsics_.has_value());
  if (!intrinsics_) {
    ruler_->setHorizon(std::nullopt);
    showResult(detected_.empty() ? tr("Not calibrated. No vanishing points yet.")
                                 : tr("Not calibrated. Tick two or three vanishing points and calibrate."));
    return;
  }
  const Intrinsics& k = *intrinsics_;
  const int width = hasPicture() ? picture_.cols : 0, height = hasPicture() ? picture_.rows : 0;
  std::optional<QLineF> horizon;
  if (width > 0) {
    if (const auto h = horizonInImage(k.focal, k.cx, k.cy, k.cvFromWorld.col(2), width, height))
      horizon = QLineF(toTool(h->first), toTool(h->second));
  }
  ruler_->setHorizon(horizon);
  const CameraAngles angles = cameraAngles(k.cvFromWorld);
  QString text = fromDocument_ ? tr("Stored calibration.") + u' ' : QString();
  text += tr("Focal length %1 px, principal point (%2, %3); the camera looks %4° down, rolled %5°.")
              .arg(number(k.focal, 1), number(k.cx, 1), number(k.cy, 1), number(angles.tiltDownDeg, 1),
                   number(angles.rollDeg, 1));
  if (k.acceptedVps.size() == 3) text += u' ' + tr("The three directions miss a right angle by %1°.").arg(number(k.orthogonalityErrorDeg, 2));
  if (width > 0 && !horizon) text += u' ' + tr("The horizon is outside the picture.");
  // Measured on the simulated station: from 640×480 live frames the zenith, far outside the
  // picture, is found too imprecisely for a 2 % focal length; from 1280×960 stills it is not.
  if (!fromDocument_ && width > 0 && width < 1000)
    text += u' ' + tr("This picture is only %1 px wide: a still at the camera's full resolution gives a more precise focal length.").arg(width);
  text += u' ' + (cameraHeight() ? tr("Camera %1 above the floor.").arg(metres(*cameraHeight()))
                                 : tr("No metric scale yet: enter the camera height or measure a known length."));
  showResult(text);
}

void CalibrationTab::setRulerMode(Mode mode) {
  modes_->button(int(mode))->setChecked(true);
  ruler_->setMode(mode);
}

void CalibrationTab::picked(Mode mode, const QPointF& a, const QPointF& b) {
  if (mode == Mode::KnownLength) {
    if (!intrinsics_) {
      showMeasure(tr("Calibrate first: the known length is measured on the calibrated floor"), true);
      return;
    }
    known_ = Pick{mode, a, b};
    remeasure();
    return;
  }
  picks_.push_back({mode, a, b});
  remeasure();
}

void CalibrationTab::remeasure() {
  ruler_->blockSignals(true);  // one redraw, not one per measurement
  ruler_->clearMeasurements();
  ruler_->blockSignals(false);
  if (known_) {
    ruler_->setKnownLength(widgets::RulerTool::Measurement{
        Mode::KnownLength, known_->a, known_->b, tr("known: %1").arg(metres(knownLength_->value()))});
  }
  knownButton_->setEnabled(known_.has_value() && intrinsics_.has_value());
  if (picks_.empty()) {
    showMeasure(known_ ? tr("Enter the known length's metres and scale from it.")
                       : tr("Click two points on the picture to measure."));
    return;
  }
  std::optional<FloorModel> model;
  try {
    model = floor();
  } catch (const InputError& e) {
    showMeasure(QString::fromStdString(e.what()), true);
    return;
  }
  if (!model) {
    for (const Pick& p : picks_) ruler_->addMeasurement({p.mode, p.a, p.b, QStringLiteral("?")});
    showMeasure(intrinsics_ ? tr("No metric scale: enter the camera height or measure a known length first.")
                            : tr("Not calibrated: calibrate from the vanishing points first."),
                true);
    return;
  }
  QString last;
  bool error = false;
  for (const Pick& p : picks_) {
    try {
      if (p.mode == Mode::Height) {
        const FloorModel::Height h = model->heightAbove(toEngine(p.a), toEngine(p.b));
        ruler_->addMeasurement({p.mode, p.a, toTool(h.topPixel), metres(h.metres)});
        last = tr("Height: %1 above the floor.").arg(metres(h.metres));
      } else {
        const double d = model->floorDistance(toEngine(p.a), toEngine(p.b));
        ruler_->addMeasurement({p.mode, p.a, p.b, metres(d)});
        last = tr("Floor distance: %1.").arg(metres(d));
      }
      error = false;
    } catch (const InputError& e) {
      ruler_->addMeasurement({p.mode, p.a, p.b, tr("no floor")});
      last = tr("Not measured: %1").arg(QString::fromStdString(e.what()));
      error = true;
    }
  }
  showMeasure(last, error);
}

bool CalibrationTab::scaleFromKnownLength() {
  if (!intrinsics_ || !known_) {
    showMeasure(tr("Calibrate, then click both ends of a known length on the floor (Known length)"), true);
    return false;
  }
  try {
    const double h = heightFromFloorLength(intrinsics_->focal, intrinsics_->cx, intrinsics_->cy,
                                           intrinsics_->cvFromWorld, toEngine(known_->a), toEngine(known_->b),
                                           knownLength_->value());
    if (h > height_->maximum()) throw InputError("it gives a camera " + std::to_string(h) + " m above the floor");
    height_->setValue(h);
  } catch (const InputError& e) {
    showMeasure(tr("No scale from the known length: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  return true;
}

bool CalibrationTab::accept() {
  if (!intrinsics_ || !hasPicture()) {
    showResult(tr("Nothing to accept: calibrate on a picture first"), true);
    return false;
  }
  if (!document_ || camera_ < 0 || camera_ >= document_->cameraCount()) {
    showResult(tr("No station is open for this camera"), true);
    return false;
  }
  if (technician_.isEmpty()) {
    showResult(tr("No technician: a calibration is accepted by a logged-in technician"), true);
    return false;
  }
  hw::CameraConfig cam = document_->camera(camera_);
  hw::CameraCalibration c;
  c.acceptedVps = intrinsics_->acceptedVps;
  c.focalPx = intrinsics_->focal;
  c.cx = intrinsics_->cx;
  c.cy = intrinsics_->cy;
  c.rotation = intrinsics_->cvFromWorld;
  c.width = picture_.cols;
  c.height = picture_.rows;
  c.heightM = cameraHeight();
  c.acceptedBy = technician_.toStdString();
  c.acceptedAt = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
  cam.calibration = c;
  accepting_ = true;
  document_->editCamera(camera_, cam, tr("calibration of %1").arg(QString::fromStdString(cam.name)));
  accepting_ = false;
  showResult(resultText_ + u' ' + tr("Accepted into the station (save the station to keep it)."));
  emit calibrationAccepted(camera_);
  return true;
}

void CalibrationTab::clearMeasurements() {
  picks_.clear();
  known_.reset();
  remeasure();
}

void CalibrationTab::showResult(const QString& text, bool error) {
  resultText_ = text;
  result_->setText(text);
  result_->setStyleSheet(error ? QStringLiteral("color: #ff6b6b;") : QString());
}

void CalibrationTab::showMeasure(const QString& text, bool error) {
  measureText_ = text;
  measure_->setText(text);
  measure_->setStyleSheet(error ? QStringLiteral("color: #ff6b6b;") : QString());
}

QString CalibrationTab::resultText() const { return resultText_; }
QString CalibrationTab::measureText() const { return measureText_; }

}  // namespace vigil::gui
