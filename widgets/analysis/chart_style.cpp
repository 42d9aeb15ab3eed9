#include "vigil/widgets/analysis/chart_style.h"

#include <QAbstractAxis>
#include <QGraphicsLayout>

namespace vigil::widgets {

void styleChart(QChart* chart, const QPalette& palette) {
  chart->setBackgroundVisible(false);
  chart->setPlotAreaBackgroundVisible(false);
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->layout()->setContentsMargins(0, 0, 0, 0);
  chart->setTitleBrush(palette.color(QPalette::WindowText));
  chart->legend()->setLabelColor(palette.color(QPalette::WindowText));
  chart->setAnimationOptions(QChart::NoAnimation);
}

void styleAxes(QChart* chart, const QPalette& palette) {
  const QColor text = palette.color(QPalette::WindowText);
  QColor grid = text;
  grid.setAlpha(50);
  for (QAbstractAxis* axis : chart->axes()) {
    axis->setLabelsColor(text);
    axis->setTitleBrush(text);
    axis->setLinePenColor(grid);
    axis->setGridLineColor(grid);
  }
}

}  // namespace vigil::widgets
