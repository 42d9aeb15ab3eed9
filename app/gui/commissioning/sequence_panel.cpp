#include "sequence_panel.h"

#include "vigil/core/error.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/common/image_conversion.h"
#include "vigil/widgets/tools/roi_tool.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace vigil::gui {

namespace {
QString level(double v) { return QLocale().toString(v, 'f', 1); }
}  // namespace

SequencePanel::SequencePanel(QWidget* parent) : QGroupBox(parent) {
  setObjectName(QStringLiteral("testSequence"));
  runButton_ = new QPushButton(this);
  runButton_->setObjectName(QStringLiteral("runTestSequence"));
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  frames_ = new QGridLayout;
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(runButton_);
  layout->addLayout(frames_);
  layout->addWidget(status_);
  layout->addStretch(1);
  connect(runButton_, &QPushButton::clicked, this, &SequencePanel::run);
  connect(&watcher_, &QFutureWatcher<SequenceTest>::finished, this, &SequencePanel::done);
  retranslate();
}

SequencePanel::~SequencePanel() { watcher_.waitForFinished(); }

void SequencePanel::retranslate() {
  setTitle(tr("Test sequence"));
  runButton_->setText(tr("Run &test sequence"));
  runButton_->setToolTip(tr("All lights off, the ambient frame, then each light on alone with the settle time"));
  if (result_) showFrames();
  else if (text_.isEmpty()) showText(tr("Not run yet."), false);
}

void SequencePanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(event);
}

void SequencePanel::run() {
  if (running()) return;
  runButton_->setEnabled(false);
  showText(tr("Running the sequence on %1…").arg(QString::fromStdString(camera_.source.describe())), false);
  const hw::CameraConfig camera = camera_;
  const hw::RigDevices devices = devices_;
  std::optional<cv::Rect> region;
  if (roi_ && roi_->hasRoi()) {
    const QRect r = roi_->roi();
    region = cv::Rect(r.x(), r.y(), r.width(), r.height());
  }
  watcher_.setFuture(QtConcurrent::run([camera, devices, region] { return runTestSequence(camera, devices, region); }));
}

void SequencePanel::done() {
  runButton_->setEnabled(true);
  SequenceTest r = watcher_.result();
  if (!r.error.empty()) {
    showText(tr("The sequence failed (all lights off): %1").arg(QString::fromStdString(r.error)), true);
    emit finished();
    return;
  }
  result_ = std::move(r);
  showFrames();
  emit finished();
}

void SequencePanel::showFrames() {
  const SequenceTest& r = *result_;
  const int count = 1 + static_cast<int>(r.lit.size());
  while (views_.size() < count) {
    auto* view = new widgets::CameraView(this);
    view->setMinimumSize(160, 120);
    view->setMaximumHeight(340);  // frames side by side, not tall strips
    auto* caption = new QLabel(this);
    caption->setAlignment(Qt::AlignCenter);
    caption->setWordWrap(true);
    const int k = static_cast<int>(views_.size());
    frames_->addWidget(view, 0, k);
    frames_->addWidget(caption, 1, k);
    views_.append(view);
    captions_.append(caption);
    if (k == 0) {
      roi_ = new widgets::RoiTool(view, this);
      roi_->setCameraId(QStringLiteral("commissioning-test-sequence"));
      connect(roi_, &widgets::RoiTool::roiChanged, this, [this] { measure(); });
    }
  }
  for (int k = 0; k < views_.size(); ++k) {
    views_[k]->setVisible(k < count);
    captions_[k]->setVisible(k < count);
  }
  const bool sameSize = !views_[0]->image().isNull() && views_[0]->image().width() == r.ambient.cols &&
                        views_[0]->image().height() == r.ambient.rows;
  views_[0]->setImage(widgets::toQImage(r.ambient));
  for (int k = 0; k < static_cast<int>(r.lit.size()); ++k) views_[k + 1]->setImage(widgets::toQImage(r.lit[static_cast<std::size_t>(k)]));
  if (!sameSize || !roi_->hasRoi())
    roi_->setRoi(QRect(r.region.x, r.region.y, r.region.width, r.region.height));
  measure();
}

void SequencePanel::measure() {
  if (!result_) return;
  SequenceTest& r = *result_;
  if (roi_->hasRoi()) {
    const QRect q = roi_->roi();
    r.region = cv::Rect(q.x(), q.y(), q.width(), q.height());
  }
  try {
    r.rises = lightRises(r.ambient, r.lit, r.region);
  } catch (const InputError& e) {
    showText(QString::fromStdString(e.what()), true);
    return;
  }
  captions_[0]->setText(tr("Ambient: level %1 in the region").arg(level(r.rises.empty() ? 0 : r.rises[0].ambientLevel)));
  QString weakest;
  for (int k = 0; k < static_cast<int>(r.rises.size()); ++k) {
    const LightRise& rise = r.rises[static_cast<std::size_t>(k)];
    captions_[k + 1]->setText(tr("Light %1: %2%3 levels").arg(k + 1).arg(rise.rise >= 0 ? QStringLiteral("+") : QString(), level(rise.rise)));
    // Below two grey levels the light is lost in the camera's noise.
    if (rise.rise < 2.0) weakest += (weakest.isEmpty() ? QString() : QStringLiteral(", ")) + QString::number(k + 1);
  }
  QString text = tr("Sequence of %1 light(s) in %2 ms, settle time %3 ms; region %4×%5 at (%6, %7), drag on the ambient frame to choose another.")
                     .arg(r.lit.size())
                     .arg(QLocale().toString(r.totalMs, 'f', 0))
                     .arg(camera_.settleMs)
                     .arg(r.region.width)
                     .arg(r.region.height)
                     .arg(r.region.x)
                     .arg(r.region.y);
  if (!weakest.isEmpty()) text += u' ' + tr("Light(s) %1 gave no visible rise: not switched, aimed elsewhere, or the settle time is too short for this camera.").arg(weakest);
  showText(text, !weakest.isEmpty());
}

void SequencePanel::showText(const QString& text, bool error) {
  text_ = text;
  error_ = error;
  status_->setText(text);
  status_->setStyleSheet(error ? QStringLiteral("color: #ff6b6b;") : QString());
}

}  // namespace vigil::gui
