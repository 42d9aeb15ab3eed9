#include "vigil/widgets/station/station_panel.h"

#include <QEvent>
#include <QFormLayout>
#include <QLabel>

#include "vigil/widgets/common/shown_text.h"
#include <QLocale>

namespace vigil::widgets {

StationPanel::StationPanel(QWidget* parent) : QWidget(parent) {
  form_ = new QFormLayout(this);
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  auto addRow = [this](QLabel*& label, QLabel*& value) {
    label = new QLabel(this);
    value = new QLabel(this);
    value->setTextFormat(Qt::PlainText);  // the source's name comes from outside
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form_->addRow(label, value);
  };
  addRow(sourceLabel_, source_);
  addRow(sceneLabel_, scene_);
  addRow(seedLabel_, seed_);
  addRow(sizeLabel_, size_);
  addRow(fpsLabel_, fps_);
  addRow(lightsLabel_, lights_);
  addRow(originLabel_, origin_);
  addRow(calibrationLabel_, calibration_);
  addRow(zonesLabel_, zones_);
  zones_->setWordWrap(true);
  refresh();
}

void StationPanel::setInfo(const StationInfo& info) {
  info_ = info;
  connected_ = true;
  refresh();
}

void StationPanel::clearInfo() {
  info_ = StationInfo();
  connected_ = false;
  zonesText_.clear();
  zonesProblem_ = false;
  refresh();
}

void StationPanel::setZonesText(const QString& text, bool problem) {
  zonesText_ = text;
  zonesProblem_ = problem;
  refresh();
}

QString StationPanel::fieldText(const QString& key) const {
  if (key == QLatin1String("source")) return source_->text();
  if (key == QLatin1String("scene")) return scene_->text();
  if (key == QLatin1String("seed")) return seed_->text();
  if (key == QLatin1String("size")) return size_->text();
  if (key == QLatin1String("fps")) return fps_->text();
  if (key == QLatin1String("lights")) return lights_->text();
  if (key == QLatin1String("origin")) return origin_->text();
  if (key == QLatin1String("calibration")) return calibration_->text();
  if (key == QLatin1String("zones")) return zones_->text();
  return {};
}

void StationPanel::refresh() {
  sourceLabel_->setText(tr("Camera:"));
  sceneLabel_->setText(tr("Scene:"));
  seedLabel_->setText(tr("Seed:"));
  sizeLabel_->setText(tr("Picture:"));
  fpsLabel_->setText(tr("Frame rate:"));
  lightsLabel_->setText(tr("Lights:"));
  originLabel_->setText(tr("Source:"));
  calibrationLabel_->setText(tr("Calibration:"));
  zonesLabel_->setText(tr("Zones:"));
  zones_->setText(zonesText_.isEmpty() ? QStringLiteral("—") : shownLine(zonesText_, 300));
  zones_->setStyleSheet(zonesProblem_ ? QStringLiteral("color: #ff6b6b;") : QString());

  const QString dash = QStringLiteral("—");
  if (!connected_) {
    for (QLabel* value : {source_, scene_, seed_, size_, fps_, lights_, origin_, calibration_}) value->setText(dash);
    return;
  }
  const QLocale locale;
  source_->setText(info_.sourceName.isEmpty() ? dash : shownLine(info_.sourceName, 120));
  scene_->setText(info_.scene.isEmpty() ? dash : info_.scene);
  seed_->setText(info_.scene.isEmpty() ? dash : QString::number(info_.seed));
  size_->setText(info_.frameSize.isEmpty()
                     ? dash
                     : tr("%1 × %2 px").arg(info_.frameSize.width()).arg(info_.frameSize.height()));
  fps_->setText(info_.nominalFps > 0.0
                    ? tr("%1 fps (nominal)").arg(locale.toString(info_.nominalFps, 'f', 1))
                    : dash);
  lights_->setText(locale.toString(info_.lightCount));
  origin_->setText(info_.source.isEmpty() ? dash : shownLine(info_.source, 120));
  if (!info_.calibrated)
    calibration_->setText(tr("none: distant lights assumed"));
  else if (info_.cameraHeightM > 0)
    calibration_->setText(tr("focal %1 px, camera %2 m above the floor")
                              .arg(locale.toString(info_.focalPx, 'f', 0), locale.toString(info_.cameraHeightM, 'f', 2)));
  else
    calibration_->setText(tr("focal %1 px, no metric scale").arg(locale.toString(info_.focalPx, 'f', 0)));
}

void StationPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) refresh();
  QWidget::changeEvent(event);
}

}  // namespace vigil::widgets
