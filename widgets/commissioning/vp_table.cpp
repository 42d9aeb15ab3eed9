#include "vigil/widgets/commissioning/vp_table.h"

#include <QEvent>
#include <QHeaderView>
#include <QSignalBlocker>

namespace vigil::widgets {

VpTable::VpTable(QWidget* parent) : QTableWidget(0, 4, parent) {
  setObjectName(QStringLiteral("vpTable"));
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setAlternatingRowColors(true);
  setWordWrap(false);
  verticalHeader()->hide();
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
  connect(this, &QTableWidget::itemSelectionChanged, this, [this] { emit vpSelected(selectedVp()); });
  retranslate();
}

void VpTable::retranslate() {
  setHorizontalHeaderLabels({tr("#"), tr("Vanishing point"), tr("Where"), tr("Support")});
}

void VpTable::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QTableWidget::changeEvent(event);
}

int VpTable::selectedVp() const {
  const QList<QTableWidgetSelectionRange> ranges = selectedRanges();
  return ranges.isEmpty() ? -1 : ranges.first().topRow();
}

void VpTable::setRows(const QVector<VpTableRow>& rows) {
  const int selected = selectedVp();
  rows_ = rows;
  {
    const QSignalBlocker blocker(this);
    clearSelection();
    setRowCount(static_cast<int>(rows.size()));
    for (int r = 0; r < rows.size(); ++r) {
      const VpTableRow& row = rows[r];
      const QString texts[] = {row.rank, row.label, row.where, row.support};
      for (int c = 0; c < 4; ++c) {
        auto* item = new QTableWidgetItem(texts[c]);
        if (c == 0 || c == 3) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        item->setToolTip(row.note);
        if (row.secondary) {
          QFont f = item->font();
          f.setItalic(true);
          item->setFont(f);
          item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
        }
        setItem(r, c, item);
      }
    }
    if (selected >= 0 && selected < rowCount()) selectRow(selected);
  }
  if (selectedVp() != selected) emit vpSelected(selectedVp());
}

}  // namespace vigil::widgets
