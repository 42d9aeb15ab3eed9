#include "depth_tab.h"

#include "depth_scene.h"
#include "vigil/core/error.h"
#include "vigil/hw/depth_source.h"
#include "vigil/hw/device_error.h"
#ifdef VIGIL_HAVE_CLOUD_VIEW
#include "vigil/widgets/depth/cloud_view_3d.h"
#endif

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace vigil::gui {
namespace {

// The planes a technician looks for in a room: floor, walls, a table or bench, a box.
planes::PlaneOptions tabOptions() {
  planes::PlaneOptions o;
  o.maxPlanes = 6;
  o.minInliers = 1500;
  return o;
}

DepthTabResult analyse(const hw::DepthFrame& frame, std::optional<Eigen::Matrix3d> K,
                       std::vector<VanishingPoint> vps) {
  DepthTabResult r;
  try {
    hw::checkDepthFrame(frame, "depth frame");
    r.points = frame.points();
    r.planes = planes::extractPlanes(r.points, tabOptions());
    r.fx = frame.intrinsics.fx, r.fy = frame.intrinsics.fy, r.cx = frame.intrinsics.cx, r.cy = frame.intrinsics.cy;
    r.width = frame.intrinsics.width, r.height = frame.intrinsics.height;
    bool vertical = false;
    for (const VanishingPoint& v : vps) vertical = vertical || v.label == VpLabel::Vertical;
    if (K && vertical) r.agreement = planes::checkPlanesAgainstVps(r.planes.planes, *K, vps, frame.colourFromDepth);
  } catch (const std::exception& e) {
    r.error = QString::fromStdString(e.what());
  }
  return r;
}

QString degrees(double value) { return QLocale().toString(value, 'f', 2) + QStringLiteral("°"); }

}  // namespace

DepthTab::DepthTab(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("depthTab"));
  auto* layout = new QHBoxLayout(this);
#ifdef VIGIL_HAVE_CLOUD_VIEW
  view_ = new widgets::CloudView3D(this);
  layout->addWidget(view_, 3);
#else
  noView_ = new QLabel(this);
  noView_->setAlignment(Qt::AlignCenter);
  noView_->setWordWrap(true);
  layout->addWidget(noView_, 3);
#endif
  auto* side = new QVBoxLayout;
  help_ = new QLabel(this);
  help_->setWordWrap(true);
  side->addWidget(help_);
  captureButton_ = new QPushButton(this);
  side->addWidget(captureButton_);
  auto* views = new QHBoxLayout;
  cameraButton_ = new QPushButton(this);
  topButton_ = new QPushButton(this);
  frontButton_ = new QPushButton(this);
  for (QPushButton* b : {cameraButton_, topButton_, frontButton_}) views->addWidget(b);
  side->addLayout(views);
  text_ = new QLabel(this);
  text_->setObjectName(QStringLiteral("depthResult"));
  text_->setWordWrap(true);
  text_->setTextFormat(Qt::RichText);
  text_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  side->addWidget(text_, 1);
  layout->addLayout(side, 1);
  connect(captureButton_, &QPushButton::clicked, this, &DepthTab::capture);
#ifdef VIGIL_HAVE_CLOUD_VIEW
  if (view_) {
    connect(cameraButton_, &QPushButton::clicked, this, [this] { view_->setViewpoint(widgets::CloudViewpoint::Camera); });
    connect(topButton_, &QPushButton::clicked, this, [this] { view_->setViewpoint(widgets::CloudViewpoint::Top); });
    connect(frontButton_, &QPushButton::clicked, this, [this] { view_->setViewpoint(widgets::CloudViewpoint::Front); });
  }
#endif
  for (QPushButton* b : {cameraButton_, topButton_, frontButton_}) b->setEnabled(view_ != nullptr);
  connect(&watcher_, &QFutureWatcher<DepthTabResult>::finished, this, &DepthTab::finished);
  retranslate();
}

DepthTab::~DepthTab() { watcher_.waitForFinished(); }

void DepthTab::retranslate() {
  help_->setText(tr("The depth camera's cloud, coloured by plane, with each region's outline and each plane's "
                    "normal. Left drag turns the view, right drag moves it, the wheel zooms."));
  captureButton_->setText(tr("&Capture depth"));
  cameraButton_->setText(tr("From the ca&mera"));
  topButton_->setText(tr("From the &top"));
  frontButton_->setText(tr("From the &side"));
  if (noView_) noView_->setText(tr("This build has no 3D view (VTK was not found); the planes are listed on the right."));
  showText();
}

void DepthTab::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void DepthTab::setColourCalibration(const Eigen::Matrix3d& K, const std::vector<VanishingPoint>& vps) {
  colourK_ = K;
  vps_ = vps;
}

void DepthTab::setDepthSource(std::shared_ptr<hw::DepthSource> source) {
  source_ = std::move(source);
  sourceError_.clear();
  showText();
}

void DepthTab::setDepthSourceProblem(const QString& problem) {
  source_.reset();
  sourceError_ = problem;
  showText();
}

void DepthTab::capture() {
  if (busy()) return;
  if (!source_) {
    sourceError_ = tr("This camera has no depth sensor.");
    showText();
    return;
  }
  sourceError_.clear();
  captureButton_->setEnabled(false);
  auto source = source_;
  auto K = colourK_;
  auto vps = vps_;
  watcher_.setFuture(QtConcurrent::run([source, K, vps] {
    try {
      for (int attempt = 0; attempt < 20; ++attempt)
        if (const auto frame = source->grab(std::chrono::milliseconds(250))) return analyse(*frame, K, vps);
      DepthTabResult r;
      r.error = QStringLiteral("the depth sensor sent no frame within 5 s");
      return r;
    } catch (const std::exception& e) {
      DepthTabResult r;
      r.error = QString::fromStdString(e.what());
      return r;
    }
  }));
}

void DepthTab::showDepthFrame(const hw::DepthFrame& frame) {
  if (busy()) return;
  captureButton_->setEnabled(false);
  watcher_.setFuture(QtConcurrent::run(analyse, frame, colourK_, vps_));
}

void DepthTab::finished() {
  captureButton_->setEnabled(true);
  result_ = watcher_.result();
#ifdef VIGIL_HAVE_CLOUD_VIEW
  if (view_ && result_->error.isEmpty()) {
    FrustumIntrinsics k{result_->fx, result_->fy, result_->cx, result_->cy, result_->width, result_->height};
    view_->setScene(depthScene(result_->points, result_->planes, k));
  }
#endif
  showText();
  emit planesReady();
}

QString DepthTab::resultText() const { return text_->text(); }

void DepthTab::showText() {
  QStringList lines;
  if (!sourceError_.isEmpty()) lines << sourceError_;
  if (!result_) {
    if (lines.isEmpty()) lines << tr("No depth frame yet: capture one.");
    text_->setText(lines.join(QStringLiteral("<br>")));
    return;
  }
  const DepthTabResult& r = *result_;
  if (!r.error.isEmpty()) {
    lines << tr("<b>No depth:</b> %1.").arg(r.error.toHtmlEscaped())
          << tr("The colour analysis goes on without depth.");
    text_->setText(lines.join(QStringLiteral("<br>")));
    return;
  }
  const QLocale locale;
  lines << tr("<b>%n plane(s)</b> in %1 points:", nullptr, static_cast<int>(r.planes.planes.size()))
               .arg(locale.toString(static_cast<qlonglong>(r.points.size())));
  for (std::size_t i = 0; i < r.planes.planes.size(); ++i) {
    const planes::Plane& p = r.planes.planes[i];
    lines << tr("<span style=\"color:%1\">■</span> plane %2: %3 points, %n region(s), %4 m from the depth camera",
                nullptr, static_cast<int>(p.regions.size()))
                 .arg(planeColour(static_cast<int>(i)).name())
                 .arg(i + 1)
                 .arg(locale.toString(p.inliers))
                 .arg(locale.toString(p.d, 'f', 3));
  }
  if (!r.agreement) {
    lines << tr("No VPs of the colour camera to check the planes against (run the VP check first).");
  } else {
    const planes::VpAgreement& a = *r.agreement;
    const QString suspect = QStringLiteral(" <span style=\"color:#ff5050\"><b>%1</b></span>")
                                .arg(tr("VP or calibration suspect"));
    if (!a.floor) lines << tr("No floor plane found: no camera height.");
    for (const planes::PlaneVpAngle& angle : a.angles) {
      const QString flag = angle.suspect ? suspect : QString();
      if (angle.role == planes::PlaneRole::Floor)
        lines << tr("Floor (plane %1) against the vertical VP: %2").arg(angle.plane + 1).arg(degrees(angle.angleDeg)) +
                     flag;
      else if (angle.vp >= 0)
        lines << tr("Wall (plane %1) against VP %2: %3, %4 off vertical")
                         .arg(angle.plane + 1)
                         .arg(angle.vp + 1)
                         .arg(degrees(angle.angleDeg))
                         .arg(degrees(angle.tiltDeg)) +
                     flag;
      else
        lines << tr("Wall (plane %1): %2 off vertical, no horizontal VP").arg(angle.plane + 1).arg(degrees(angle.tiltDeg)) +
                     flag;
    }
    if (a.cameraHeight)
      lines << tr("<b>Camera height above the floor: %1 m</b> (the calibration's metric scale)")
                   .arg(locale.toString(*a.cameraHeight, 'f', 3));
  }
  text_->setText(lines.join(QStringLiteral("<br>")));
}

}  // namespace vigil::gui
