#include "vigil/widgets/health/camera_health_table.h"

#include <QDateTime>
#include <QHeaderView>
#include <QLocale>

namespace vigil::widgets {
namespace {

QTableWidgetItem* cell(const QString& text, Qt::Alignment align = Qt::AlignLeft | Qt::AlignVCenter) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  item->setTextAlignment(align);
  return item;
}

QString number(double v, int decimals) { return QLocale().toString(v, 'f', decimals); }

}  // namespace

QString localTimeOfDay(hw::WallClock::time_point t) {
  const qint64 ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count();
  return QDateTime::fromMSecsSinceEpoch(ms).toLocalTime().toString(QStringLiteral("HH:mm:ss"));
}

TileHealth tileHealth(const hw::CameraHealth& h) {
  if (h.offlineSince)
    return {CameraHealthTable::tr("offline since %1").arg(localTimeOfDay(*h.offlineSince)), false};
  if (!h.online) return {CameraHealthTable::tr("connecting…"), true};
  return {CameraHealthTable::tr("OK · %1 fps").arg(number(h.fps, 1)), true};
}

CameraHealthTable::CameraHealthTable(QWidget* parent) : QTableWidget(0, ColumnCount, parent) {
  setHorizontalHeaderLabels({tr("Camera"), tr("State"), tr("Frames/s"), tr("Dropped"), tr("Last frame"),
                             tr("Reconnections"), tr("Outages")});
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  verticalHeader()->hide();
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setStretchLastSection(true);
  setAccessibleName(tr("Camera health"));
}

void CameraHealthTable::showHealth(const std::vector<hw::CameraHealth>& cameras) {
  setRowCount(static_cast<int>(cameras.size()));
  const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
  for (int row = 0; row < static_cast<int>(cameras.size()); ++row) {
    const hw::CameraHealth& h = cameras[static_cast<std::size_t>(row)];
    setItem(row, Camera, cell(QString::fromStdString(h.camera)));
    const TileHealth state = tileHealth(h);
    QTableWidgetItem* stateCell = cell(h.offlineSince ? state.text : h.online ? tr("online") : state.text);
    if (!state.healthy) stateCell->setForeground(QColor(0xE5, 0x39, 0x35));
    if (!h.lastError.empty()) stateCell->setToolTip(QString::fromStdString(h.lastError));
    setItem(row, State, stateCell);
    setItem(row, Fps, cell(h.online ? number(h.fps, 1) : QStringLiteral("—"), right));
    setItem(row, Dropped, cell(QLocale().toString(static_cast<qulonglong>(h.dropped)), right));
    setItem(row, LastFrame, cell(h.lastFrameAgeMs < 0 ? tr("none yet")
                                                      : tr("%1 s ago").arg(number(h.lastFrameAgeMs / 1000.0, 1)),
                                 right));
    setItem(row, Reconnects, cell(QLocale().toString(h.reconnects), right));
    QStringList times;
    for (const hw::HealthOutage& o : h.outages)
      times << (o.end ? tr("%1 – %2").arg(localTimeOfDay(o.start), localTimeOfDay(*o.end))
                      : tr("%1 – still out").arg(localTimeOfDay(o.start)));
    QTableWidgetItem* outages = cell(QLocale().toString(static_cast<int>(h.outages.size())), right);
    outages->setToolTip(times.join(QLatin1Char('\n')));
    setItem(row, Outages, outages);
  }
}

}  // namespace vigil::widgets
