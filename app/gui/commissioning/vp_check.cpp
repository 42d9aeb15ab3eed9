#include "vp_check.h"

#include "enhance_capture.h"
#include "still_picture.h"
#include "vp_rows.h"
#include "zones_file.h"

#include "vigil/core/error.h"
#include "vigil/vp/vp_detector.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/common/image_conversion.h"
#include "vigil/widgets/commissioning/line_tool.h"
#include "vigil/widgets/commissioning/vp_table.h"
#include "vigil/widgets/overlays/vp_overlay.h"

#include <QDateTime>
#include <QDir>
#include <QEvent>
#include <QException>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

namespace vigil::gui {

namespace {

QJsonObject toJson(const VanishingPoint& v) {
  return {{QStringLiteral("x"), v.x}, {QStringLiteral("y"), v.y}, {QStringLiteral("w"), v.w},
          {QStringLiteral("label"), QString::fromLatin1(toString(v.label))}};
}

}  // namespace

VpCheck::VpCheck(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("vpCheck"));
  view_ = new widgets::CameraView(this);
  overlay_ = new widgets::VpOverlay(this);
  view_->addOverlay(overlay_);
  lineTool_ = new widgets::LineTool(this);
  view_->setTool(lineTool_);
  table_ = new widgets::VpTable(this);
  table_->setMaximumHeight(180);
  tableNote_ = new QLabel(this);
  tableNote_->setWordWrap(true);
  help_ = new QLabel(this);
  help_->setWordWrap(true);
  result_ = new QLabel(this);
  result_->setObjectName(QStringLiteral("vpCheckResult"));
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  pictureButton_ = new QPushButton(this);
  openButton_ = new QPushButton(this);
  enhanceButton_ = new QPushButton(this);
  enhanceButton_->setObjectName(QStringLiteral("vpEnhanceButton"));
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 100);
  progress_->hide();
  enhance_ = new EnhanceCapture(this);
  detectButton_ = new QPushButton(this);
  clearButton_ = new QPushButton(this);
  recordButton_ = new QPushButton(this);
  auto* side = new QVBoxLayout;
  side->addWidget(help_);
  side->addWidget(pictureButton_);
  side->addWidget(openButton_);
  side->addWidget(enhanceButton_);
  side->addWidget(progress_);
  side->addWidget(detectButton_);
  side->addWidget(clearButton_);
  side->addWidget(result_, 1);
  side->addWidget(recordButton_);
  auto* picture = new QVBoxLayout;
  picture->addWidget(view_, 1);
  picture->addWidget(table_);
  picture->addWidget(tableNote_);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(picture, 3);
  layout->addLayout(side, 1);

  connect(pictureButton_, &QPushButton::clicked, this, &VpCheck::takePicture);
  connect(openButton_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Still picture of the camera"), QString(),
                                                      tr("Pictures (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)"));
    if (!file.isEmpty()) openPicture(file);
  });
  connect(detectButton_, &QPushButton::clicked, this, &VpCheck::detect);
  connect(enhanceButton_, &QPushButton::clicked, this, [this] {
    if (enhance_->running()) {
      enhance_->cancel();
    } else if (latestFrame_.isNull()) {
      showText(tr("No live frame yet"), true);
    } else {
      enhance_->start();
    }
    updateEnhanceButton();
  });
  connect(enhance_, &EnhanceCapture::progressed, this, [this](double fraction, const QString& step) {
    progress_->setValue(static_cast<int>(std::lround(100 * fraction)));
    progress_->show();
    showText(step);
  });
  connect(enhance_, &EnhanceCapture::finished, this, [this](const cv::Mat& bgr) {
    updateEnhanceButton();
    setPicture(bgr);
    enhancedSize_ = cv::Size(bgr.cols, bgr.rows);
    detect();
  });
  connect(enhance_, &EnhanceCapture::failed, this, [this](const QString& reason) {
    updateEnhanceButton();
    showText(tr("%1; the picture is unchanged.").arg(reason), true);
  });
  connect(enhance_, &EnhanceCapture::cancelled, this, [this] {
    updateEnhanceButton();
    showText(tr("Enhancement cancelled; the picture is unchanged."));
  });
  connect(clearButton_, &QPushButton::clicked, this, &VpCheck::clearLines);
  connect(recordButton_, &QPushButton::clicked, this, &VpCheck::recordCheck);
  connect(lineTool_, &widgets::LineTool::linesChanged, this, [this] { recompute(); });
  connect(lineTool_, &widgets::CameraTool::messageEmitted, this, [this](const QString& m) { showText(m); });
  connect(&watcher_, &QFutureWatcher<VpResult>::finished, this, &VpCheck::detected);
  connect(table_, &widgets::VpTable::vpSelected, overlay_, &widgets::VpOverlay::setHighlighted);
  retranslate();
  recompute();
}

VpCheck::~VpCheck() {
  try {
    watcher_.waitForFinished();  // rethrows what the detection threw (Qt 6): nobody listens now
  } catch (...) {
  }
}

void VpCheck::retranslate() {
  help_->setText(tr("Take a still picture, detect the vanishing points, then drag two or more lines by hand "
                    "along edges that run to one of them (rails, platform edge). Vigil compares the point "
                    "where your lines meet with the nearest detection."));
  pictureButton_->setText(tr("Take &picture"));
  openButton_->setText(tr("&Open picture…"));
  openButton_->setToolTip(tr("A still from the camera's full-resolution stream (its snapshot): the vanishing points far "
                             "outside the picture, and so the focal length, are found more precisely than on a live frame"));
  detectButton_->setText(tr("&Detect vanishing points"));
  enhanceButton_->setToolTip(tr("Takes %1 live frames %2 s apart and fuses them into a sharper picture %3 pixels wide "
                                "(640×480 frames give 1280×960), then detects the vanishing points on it")
                                 .arg(EnhanceCapture::kFrames)
                                 .arg(EnhanceCapture::kIntervalMs / 1000)
                                 .arg(EnhanceCapture::kTargetWidth));
  updateEnhanceButton();
  clearButton_->setText(tr("C&lear lines"));
  recordButton_->setText(tr("&Record check"));
  recordButton_->setToolTip(tr("Append this check to the camera's commissioning log"));
  showRows();
  recompute();
}

void VpCheck::updateEnhanceButton() {
  const bool busy = enhance_->running();
  enhanceButton_->setText(busy ? tr("&Cancel enhancement") : tr("&Enhance from %1 frames").arg(EnhanceCapture::kFrames));
  if (!busy) progress_->hide();
}

void VpCheck::showRows() {
  const QVector<widgets::VpTableRow> rows = detection_ ? vpTableRows(*detection_) : QVector<widgets::VpTableRow>{};
  table_->setRows(rows);
  overlay_->setHighlighted(table_->selectedVp());
  const bool secondary = std::any_of(rows.begin(), rows.end(), [](const widgets::VpTableRow& r) { return r.secondary; });
  tableNote_->setText(secondary ? tr("Secondary vanishing points (in italics) are not part of the Manhattan frame: "
                                     "stairs, escalators, walls turned about the vertical.")
                                : QString());
  tableNote_->setVisible(secondary);
}

void VpCheck::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void VpCheck::setCamera(const QString& camera, const QString& logFile) {
  if (camera != camera_) enhance_->cancel();  // another camera's frames must not be fused in
  camera_ = camera;
  logFile_ = logFile.isEmpty() ? cameraDataFile(QStringLiteral("commissioning"), camera, QStringLiteral("-vp-checks.jsonl")) : logFile;
}

void VpCheck::showLiveFrame(const QImage& frame) {
  latestFrame_ = frame;
  enhance_->offerFrame(frame);
  if (!hasPicture() && isVisible()) view_->setImage(frame);  // see ZoneEditor::showLiveFrame
}

void VpCheck::takePicture() {
  if (latestFrame_.isNull()) {
    showText(tr("No live frame yet"), true);
    return;
  }
  setPicture(bgrCopy(latestFrame_));
}

bool VpCheck::openPicture(const QString& file) {
  QImage image;
  if (!image.load(file)) {
    showText(tr("Cannot read the picture %1").arg(QFileInfo(file).fileName()), true);
    return false;
  }
  setPicture(bgrCopy(image));
  return true;
}

void VpCheck::setPicture(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    showText(tr("The picture must be an 8-bit colour image"), true);
    return;
  }
  picture_ = bgr.clone();
  enhancedSize_.reset();
  detection_.reset();
  overlay_->clear();
  showRows();
  view_->setImage(widgets::toQImage(picture_));
  lineTool_->clear();
  recompute();
}

void VpCheck::detect() {
  if (!hasPicture()) takePicture();
  if (!hasPicture() || detecting()) return;
  showText(tr("Detecting the vanishing points…"));
  const cv::Mat picture = picture_;
  watcher_.setFuture(QtConcurrent::run([picture] { return detectVanishingPoints(picture); }));
  detectButton_->setEnabled(false);
}

void VpCheck::detected() {
  detectButton_->setEnabled(true);
  try {
    try {
      detection_ = watcher_.result();
    } catch (const QUnhandledException& e) {  // QtConcurrent wraps what is not a QException
      if (e.exception()) std::rethrow_exception(e.exception());
      throw;
    }
    overlay_->setResult(*detection_);
    showRows();
  } catch (const std::exception& e) {
    detection_.reset();
    overlay_->clear();
    showRows();
    showText(tr("Detection failed: %1").arg(QString::fromStdString(e.what())), true);
    emit detectionReady();
    return;
  }
  recompute();
  emit detectionReady();
}

void VpCheck::clearLines() { lineTool_->clear(); }

void VpCheck::recompute() {
  check_.reset();
  const QVector<QLineF> lines = lineTool_->lines();
  QString detectionText;
  if (detection_) {
    detectionText = tr("%n vanishing point(s) detected", nullptr, static_cast<int>(detection_->vps.size()));
    if (detection_->focal) detectionText += tr(" (focal length %1 px)").arg(QLocale().toString(*detection_->focal, 'f', 0));
    detectionText += u'.';
  } else {
    detectionText = hasPicture() ? tr("Not detected yet.") : tr("No picture yet.");
  }
  if (enhancedSize_)
    detectionText = tr("Enhanced picture from %1 live frames (%2×%3).")
                        .arg(EnhanceCapture::kFrames).arg(enhancedSize_->width).arg(enhancedSize_->height) +
                    u' ' + detectionText;
  recordButton_->setEnabled(false);
  if (!hasPicture() || lines.size() < 2) {
    showText(detectionText + u' ' + tr("Lines drawn: %1 (at least 2 needed).").arg(lines.size()));
    return;
  }
  std::vector<cv::Vec4d> segments;
  // Tool coordinates are continuous (pixel i covers [i, i + 1)); the engine's pixel i is at i.
  for (const QLineF& l : lines) segments.emplace_back(l.x1() - 0.5, l.y1() - 0.5, l.x2() - 0.5, l.y2() - 0.5);
  VpCheckResult r;
  try {
    r.manual = vpFromSegments(segments, picture_.cols, picture_.rows);
  } catch (const InputError& e) {
    showText(detectionText + u' ' + tr("Your lines give no vanishing point: %1").arg(QString::fromStdString(e.what())), true);
    return;
  }
  QString text = detectionText + u' ';
  const VanishingPoint& m = r.manual.vp;
  text += m.atInfinity() ? tr("Your lines are parallel in the picture (direction %1, %2).")
                                .arg(QLocale().toString(m.x, 'f', 3), QLocale().toString(m.y, 'f', 3))
                         : tr("Your lines meet at (%1, %2), within %3 px of every line.")
                               .arg(QLocale().toString(m.x, 'f', 1), QLocale().toString(m.y, 'f', 1),
                                    QLocale().toString(r.manual.residualPx, 'f', 1));
  if (detection_ && !detection_->vps.empty() && detection_->focal) {
    const auto [index, angle] = nearestVp(m, detection_->vps, *detection_->focal, picture_.cols, picture_.rows);
    r.nearest = index;
    r.angleDeg = angle;
    const VanishingPoint& d = detection_->vps[static_cast<size_t>(index)];
    if (!m.atInfinity() && !d.atInfinity()) r.pixels = std::hypot(m.x - d.x, m.y - d.y);
    text += u' ' + tr("Nearest detection: the %1 vanishing point, %2° away%3.")
                       .arg(QString::fromLatin1(toString(d.label)), QLocale().toString(angle, 'f', 2),
                            r.pixels ? tr(" (%1 px)").arg(QLocale().toString(*r.pixels, 'f', 1)) : QString());
  } else if (detection_) {
    text += u' ' + tr("No detection to compare with (no focal length or no vanishing point).");
  }
  check_ = r;
  recordButton_->setEnabled(true);
  showText(text);
}

bool VpCheck::recordCheck() {
  if (!check_) {
    showText(tr("Nothing to record: draw at least two lines first"), true);
    return false;
  }
  QJsonArray lines;
  for (const QLineF& l : lineTool_->lines()) lines.append(QJsonArray{l.x1(), l.y1(), l.x2(), l.y2()});
  QJsonObject entry{{QStringLiteral("time"), QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)},
                    {QStringLiteral("camera"), camera_},
                    {QStringLiteral("technician"), technician_},
                    {QStringLiteral("image_size"), QJsonArray{picture_.cols, picture_.rows}},
                    {QStringLiteral("lines"), lines},
                    {QStringLiteral("manual_vp"), toJson(check_->manual.vp)},
                    {QStringLiteral("residual_px"), check_->manual.residualPx}};
  if (detection_) {
    QJsonArray vps;
    for (int i = 0; i < static_cast<int>(detection_->vps.size()); ++i) {
      const VanishingPoint& v = detection_->vps[static_cast<size_t>(i)];
      QJsonObject o = toJson(v);
      o.insert(QStringLiteral("support"), vpSupport(*detection_, i));
      o.insert(QStringLiteral("secondary"), v.label == VpLabel::Other);
      vps.append(o);
    }
    entry.insert(QStringLiteral("detected_vps"), vps);
    if (detection_->focal) entry.insert(QStringLiteral("focal_px"), *detection_->focal);
    if (check_->nearest >= 0) {
      entry.insert(QStringLiteral("nearest"), check_->nearest);
      entry.insert(QStringLiteral("angle_deg"), check_->angleDeg);
    }
  }
  QDir().mkpath(QFileInfo(logFile_).absolutePath());
  QFile f(logFile_);
  const QByteArray line = QJsonDocument(entry).toJson(QJsonDocument::Compact) + '\n';
  // The log is owner-only (mode 600), like every file the station writes.
  if (!f.open(QIODevice::Append | QIODevice::WriteOnly) ||
      !f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner) || f.write(line) != line.size() ||
      !f.flush()) {
    showText(tr("The check was not recorded: %1").arg(f.errorString()), true);
    return false;
  }
  f.close();
  showText(text_ + u' ' + tr("Recorded in %1.").arg(QFileInfo(logFile_).fileName()));
  emit checkRecorded(logFile_);
  return true;
}

void VpCheck::showText(const QString& text, bool error) {
  text_ = text;
  result_->setText(text);
  result_->setStyleSheet(error ? QStringLiteral("color: #ff6b6b;") : QString());
}

QString VpCheck::resultText() const { return text_; }

}  // namespace vigil::gui
