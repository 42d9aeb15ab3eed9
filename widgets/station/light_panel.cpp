#include "vigil/widgets/station/light_panel.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace vigil::widgets {
namespace {

QString lampStyle(bool on) {
  // A round lamp: amber when lit, dark grey when off (the colours of the relay board LEDs).
  return on ? QStringLiteral("background:#ffb000; border:1px solid #ffd470; border-radius:7px;")
            : QStringLiteral("background:#3a3c40; border:1px solid #55585c; border-radius:7px;");
}

}  // namespace

LightPanel::LightPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  empty_ = new QLabel(this);
  empty_->setEnabled(false);
  layout->addWidget(empty_);
  rowsLayout_ = new QVBoxLayout;  // one QHBoxLayout per light
  layout->addLayout(rowsLayout_);
  allOff_ = new QPushButton(this);
  allOff_->setEnabled(false);
  layout->addWidget(allOff_);
  layout->addStretch(1);
  connect(allOff_, &QPushButton::clicked, this, &LightPanel::allOffRequested);
  refresh();
}

QPushButton* LightPanel::toggleButton(int light) const {
  if (light < 1 || light > rows_.size()) return nullptr;
  return rows_[light - 1].button;
}

void LightPanel::setStates(const QVector<bool>& states) {
  if (states.size() != rows_.size()) rebuild(static_cast<int>(states.size()));
  states_ = states;
  refresh();
}

void LightPanel::rebuild(int count) {
  for (Row& row : rows_) {
    delete row.lamp;
    delete row.button;
  }
  rows_.clear();
  // The row layouts are empty now; deleting a layout item deletes the layout.
  while (QLayoutItem* item = rowsLayout_->takeAt(0)) delete item;
  empty_->setVisible(count == 0);
  for (int k = 1; k <= count; ++k) {
    Row row;
    row.lamp = new QLabel(this);
    row.lamp->setFixedSize(14, 14);
    row.button = new QPushButton(this);
    row.button->setCheckable(true);
    auto* line = new QHBoxLayout;
    line->addWidget(row.lamp);
    line->addWidget(row.button, 1);
    rowsLayout_->addLayout(line);
    // The button shows the confirmed state only: a click asks for the opposite state and
    // the button goes back to the confirmed one until setStates() reports the change.
    connect(row.button, &QPushButton::clicked, this, [this, k] {
      const bool on = k <= states_.size() && states_[k - 1];
      refresh();
      emit toggleRequested(k, !on);
    });
    rows_.push_back(row);
  }
  allOff_->setEnabled(count > 0);
}

void LightPanel::refresh() {
  empty_->setText(tr("No lights connected"));
  allOff_->setText(tr("All off"));
  allOff_->setToolTip(tr("Switch every light off"));
  for (int k = 0; k < rows_.size(); ++k) {
    const bool on = k < states_.size() && states_[k];
    Row& row = rows_[k];
    row.lamp->setStyleSheet(lampStyle(on));
    row.lamp->setAccessibleName(on ? tr("Light %1 is on").arg(k + 1)
                                   : tr("Light %1 is off").arg(k + 1));
    row.lamp->setToolTip(row.lamp->accessibleName());
    const QSignalBlocker blocker(row.button);
    row.button->setChecked(on);
    row.button->setText(on ? tr("Light %1: on").arg(k + 1) : tr("Light %1: off").arg(k + 1));
    row.button->setToolTip(on ? tr("Switch light %1 off").arg(k + 1)
                              : tr("Switch light %1 on").arg(k + 1));
  }
}

void LightPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) refresh();
  QWidget::changeEvent(event);
}

}  // namespace vigil::widgets
