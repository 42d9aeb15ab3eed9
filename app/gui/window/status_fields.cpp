#include "window/status_fields.h"

#include "window/display_name.h"
#include "vigil/widgets/common/shown_text.h"

#include <QLabel>
#include <QLocale>
#include <QStringList>
#include <QWidget>

#include <chrono>

namespace vigil::gui {

StatusFields::StatusFields(QWidget* parent) : QObject(parent) {
  // The source's name comes from the device or the station file: never markup.
  source_ = widgets::plainLabel(new QLabel(parent));
  fps_ = widgets::plainLabel(new QLabel(parent));
  frame_ = widgets::plainLabel(new QLabel(parent));
  lights_ = widgets::plainLabel(new QLabel(parent));
  timer_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (hasFrame_) flushFrameTexts();
  });
}

void StatusFields::showConnected(const QString& sourceName, bool calibrated) {
  connected_ = true;
  sourceName_ = sourceName;
  calibrated_ = calibrated;
  sourceError_.clear();
  showSourceText();
}

void StatusFields::showSourceFailed(const QString& message) {
  sourceError_ = message;
  forgetFrames();
  showSourceText();
}

void StatusFields::addFrame(quint64 sequence, qint64 exposureNs) {
  meter_.addFrame(widgets::FrameRateMeter::Clock::time_point(
      std::chrono::duration_cast<widgets::FrameRateMeter::Clock::duration>(
          std::chrono::nanoseconds(exposureNs))));
  lastSequence_ = sequence;
  hasFrame_ = true;
  dirty_ = true;
  if (!clock_.isValid() || clock_.elapsed() >= 250)
    flushFrameTexts();
  else if (!timer_.isActive())
    timer_.start(250 - static_cast<int>(clock_.elapsed()));
}

void StatusFields::forgetFrames() {
  meter_.reset();
  hasFrame_ = false;
  dirty_ = true;  // the dashes are written now
  flushFrameTexts();
}

void StatusFields::showLightStates(const QVector<bool>& states) {
  lightStates_ = states;
  showLightsText();
}

void StatusFields::flushFrameTexts() const {
  if (!dirty_) return;
  dirty_ = false;
  clock_.start();
  const QLocale locale;
  fps_->setText(hasFrame_ ? tr("%1 fps").arg(locale.toString(meter_.fps(), 'f', 1)) : tr("— fps"));
  frame_->setText(hasFrame_ ? tr("Frame %1").arg(lastSequence_) : tr("Frame —"));
  emit frameTextsShown();
}

QString StatusFields::text(const QString& key) const {
  if (hasFrame_) flushFrameTexts();
  if (key == QLatin1String("source")) return source_->text();
  if (key == QLatin1String("fps")) return fps_->text();
  if (key == QLatin1String("frame")) return frame_->text();
  if (key == QLatin1String("lights")) return lights_->text();
  return {};
}

void StatusFields::retranslate() {
  showSourceText();
  showLightsText();
  dirty_ = true;
  flushFrameTexts();
}

void StatusFields::showSourceText() {
  if (!sourceError_.isEmpty())
    source_->setText(tr("Camera: failed"));
  else if (connected_)
  {
    // Bounded: the status bar's fields share one line.
    const QString name = widgets::shownLine(displayName(sourceName_), 48);
    source_->setText(calibrated_ ? tr("Camera: %1").arg(name) : tr("Camera: %1 (uncalibrated)").arg(name));
  }
  else
    source_->setText(tr("Camera: connecting…"));
}

void StatusFields::showLightsText() {
  if (lightStates_.isEmpty()) {
    lights_->setText(tr("Lights: —"));
    return;
  }
  QStringList parts;
  for (int k = 0; k < lightStates_.size(); ++k)
    parts << (lightStates_[k] ? tr("%1 on").arg(k + 1) : tr("%1 off").arg(k + 1));
  lights_->setText(tr("Lights: %1").arg(parts.join(QStringLiteral(" · "))));
}

}  // namespace vigil::gui
