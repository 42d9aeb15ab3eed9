#include "vigil/widgets/analysis/distance_chart.h"

#include "vigil/widgets/analysis/chart_style.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QCoreApplication>
#include <QEvent>
#include <QHorizontalBarSeries>
#include <QValueAxis>

#include <algorithm>

namespace vigil::widgets {

DistanceChart::DistanceChart(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setChart(new QChart);
  styleChart(chart(), palette());
  rebuild();
}

QString DistanceChart::displayName(const QString& engineName) {
  if (engineName == QLatin1String("half-cylinder")) return tr("half-cylinder");
  if (engineName == QLatin1String("prism")) return tr("prism");
  if (engineName == QLatin1String("cuboid")) return tr("cuboid");
  return engineName;
}

void DistanceChart::setDistances(const QMap<QString, double>& distances) {
  if (updateInPlace(distances)) return;
  distances_ = distances;
  rebuild();
}

namespace {

// Room for the longest bar's label.
double axisTop(const QMap<QString, double>& distances) {
  double top = 0.0;
  for (double d : distances) top = std::max(top, d);
  return std::max(0.5, top * 1.5);
}

}  // namespace

bool DistanceChart::updateInPlace(const QMap<QString, double>& distances) {
  if (!best_ || !others_ || !values_ || distances.isEmpty() || distances.keys() != distances_.keys()) return false;
  distances_ = distances;
  const QString bestName = bestTemplate();
  int i = 0;
  for (auto it = distances_.cbegin(); it != distances_.cend(); ++it, ++i) {
    const bool isBest = it.key() == bestName;
    best_->replace(i, isBest ? it.value() : 0.0);
    others_->replace(i, isBest ? 0.0 : it.value());
  }
  values_->setRange(0.0, axisTop(distances_));
  return true;
}

QString DistanceChart::bestTemplate() const {
  QString best;
  double lowest = 0;
  for (auto it = distances_.cbegin(); it != distances_.cend(); ++it)
    if (best.isEmpty() || it.value() < lowest) {
      best = it.key();
      lowest = it.value();
    }
  return best;
}

void DistanceChart::rebuild() {
  QChart* c = chart();
  c->removeAllSeries();
  for (QAbstractAxis* axis : c->axes()) {
    c->removeAxis(axis);
    delete axis;
  }
  best_ = others_ = nullptr;
  values_ = nullptr;
  c->setTitle(tr("Template distance d (lower fits better)"));
  if (distances_.isEmpty()) return;

  // Two sets on the same categories: the best template in the accent colour, the others
  // grey; each category has a value in only one of them.
  auto* best = new QBarSet(tr("fitted shape"));
  auto* others = new QBarSet(tr("other templates"));
  best->setColor(QColor(0x4d, 0xd0, 0xe1));
  others->setColor(QColor(0x78, 0x80, 0x88));
  best->setBorderColor(Qt::transparent);
  others->setBorderColor(Qt::transparent);
  QStringList categories;
  const QString bestName = bestTemplate();
  for (auto it = distances_.cbegin(); it != distances_.cend(); ++it) {
    categories << displayName(it.key());
    const bool isBest = it.key() == bestName;
    *best << (isBest ? it.value() : 0.0);
    *others << (isBest ? 0.0 : it.value());
  }
  auto* series = new QHorizontalBarSeries;
  series->append(others);
  series->append(best);
  series->setBarWidth(0.9);
  series->setLabelsVisible(true);
  series->setLabelsFormat(QStringLiteral("@value"));
  series->setLabelsPrecision(3);
  // Past each bar's end, in the axes' text colour: a near-zero distance (the best fit) keeps
  // its whole label in view and readable on the chart's background, in either theme (inside
  // the bar, white on a sliver of cyan spilled onto a light background).
  series->setLabelsPosition(QAbstractBarSeries::LabelsOutsideEnd);
  const QColor text = palette().color(QPalette::WindowText);
  best->setLabelColor(text);
  others->setLabelColor(text);
  c->addSeries(series);
  auto* names = new QBarCategoryAxis;
  names->append(categories);
  c->addAxis(names, Qt::AlignLeft);
  series->attachAxis(names);
  auto* values = new QValueAxis;
  values->setRange(0.0, axisTop(distances_));
  values->setLabelFormat(QStringLiteral("%.2f"));
  values->setTickCount(3);
  c->addAxis(values, Qt::AlignBottom);
  series->attachAxis(values);
  styleAxes(c, palette());
  c->legend()->setVisible(false);
  best_ = best;
  others_ = others;
  values_ = values;
}

void DistanceChart::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange || event->type() == QEvent::PaletteChange) rebuild();
  QChartView::changeEvent(event);
}

}  // namespace vigil::widgets
