#include "vigil/widgets/analysis/profile_chart.h"

#include "vigil/widgets/analysis/chart_style.h"
#include "vigil/widgets/analysis/distance_chart.h"

#include <QChartView>
#include <QEvent>
#include <QHBoxLayout>
#include <QStringList>
#include <QVBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QValueAxis>

namespace vigil::widgets {
namespace {

QLineSeries* curve(const QVector<QPointF>& points, const QString& name, const QPen& pen) {
  auto* series = new QLineSeries;
  series->setName(name);
  series->append(points);
  series->setPen(pen);
  return series;
}

}  // namespace

ProfileChart::ProfileChart(QWidget* parent) : QWidget(parent) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  auto* layout = new QHBoxLayout;
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  column->addLayout(layout, 1);
  for (QChartView** view : {&nxView_, &nzView_}) {
    *view = new QChartView(new QChart, this);
    (*view)->setRenderHint(QPainter::Antialiasing);
    (*view)->setMinimumHeight(70);
    styleChart((*view)->chart(), palette());
    layout->addWidget(*view, 1);
  }
  noneLabel_ = new QLabel(this);
  noneLabel_->setAlignment(Qt::AlignCenter);
  noneLabel_->setWordWrap(true);
  layout->addWidget(noneLabel_, 1);
  legend_ = new QLabel(this);
  legend_->setObjectName(QStringLiteral("profileLegend"));
  legend_->setAlignment(Qt::AlignCenter);
  legend_->setWordWrap(true);
  column->addWidget(legend_);
  rebuild();
}

QColor ProfileChart::templateColour(const QString& engineName) {
  if (engineName == QLatin1String("half-cylinder")) return {0x43, 0xa0, 0x47};
  if (engineName == QLatin1String("prism")) return {0xab, 0x47, 0xbc};
  if (engineName == QLatin1String("cuboid")) return {0xe5, 0x39, 0x35};
  return {0x9e, 0x9e, 0x9e};
}

void ProfileChart::setProfiles(const ProfileSet& profiles) {
  if (updateInPlace(profiles)) return;
  profiles_ = profiles;
  none_.clear();
  rebuild();
}

void ProfileChart::showNone(const QString& why) {
  profiles_ = {};
  none_ = why;
  rebuild();
}

// The same templates as drawn: only the curves' points change (no new series, axes, legend
// or chart layout).
bool ProfileChart::updateInPlace(const ProfileSet& profiles) {
  if (profiles_.isEmpty() || profiles.isEmpty() || profiles.templateNx.keys() != profiles_.templateNx.keys() ||
      profiles.templateNz.keys() != profiles_.templateNz.keys())
    return false;
  // rebuild() drew the templates in the map's order, then the measured curve.
  auto linesOf = [](QChartView* view, int count) {
    QVector<QLineSeries*> lines;
    for (QAbstractSeries* s : view->chart()->series())
      if (auto* line = qobject_cast<QLineSeries*>(s)) lines.append(line);
    return lines.size() == count ? lines : QVector<QLineSeries*>();
  };
  const QVector<QLineSeries*> nx = linesOf(nxView_, static_cast<int>(profiles.templateNx.size()) + 1);
  const QVector<QLineSeries*> nz = linesOf(nzView_, static_cast<int>(profiles.templateNz.size()) + 1);
  if (nx.isEmpty() || nz.isEmpty()) return false;
  auto refill = [](const QVector<QLineSeries*>& lines, const QVector<QPointF>& measured,
                   const QMap<QString, QVector<QPointF>>& templates) {
    int i = 0;
    for (auto it = templates.cbegin(); it != templates.cend(); ++it) lines[i++]->replace(it.value());
    lines[i]->replace(measured);
  };
  refill(nx, profiles.measuredNx, profiles.templateNx);
  refill(nz, profiles.measuredNz, profiles.templateNz);
  profiles_ = profiles;
  none_.clear();
  return true;
}

QString ProfileChart::noneText() const { return noneLabel_->isVisible() ? noneLabel_->text() : QString(); }

int ProfileChart::seriesCount(int chart) const {
  const QChartView* view = chart == 0 ? nxView_ : nzView_;
  return static_cast<int>(view->chart()->series().size());
}

void ProfileChart::rebuild() {
  const bool shown = !profiles_.isEmpty();
  nxView_->setVisible(shown);
  nzView_->setVisible(shown);
  noneLabel_->setVisible(!shown);
  noneLabel_->setText(none_.isEmpty() ? tr("No profile yet.") : none_);

  const QColor text = palette().color(QPalette::WindowText);
  auto fill = [&](QChartView* view, const QString& title, const QVector<QPointF>& measured,
                  const QMap<QString, QVector<QPointF>>& templates, double low) {
    QChart* c = view->chart();
    c->removeAllSeries();
    for (QAbstractAxis* axis : c->axes()) {
      c->removeAxis(axis);
      delete axis;
    }
    c->setTitle(title);
    if (!shown) return;
    for (auto it = templates.cbegin(); it != templates.cend(); ++it) {
      QPen pen(templateColour(it.key()), 1.6, Qt::DashLine);
      c->addSeries(curve(it.value(), DistanceChart::displayName(it.key()), pen));
    }
    c->addSeries(curve(measured, tr("measured"), QPen(text, 2.6)));
    auto* x = new QValueAxis;
    x->setRange(-1.0, 1.0);
    x->setTickCount(3);
    x->setLabelFormat(QStringLiteral("%.0f"));
    auto* y = new QValueAxis;
    y->setRange(low, 1.0);
    y->setTickCount(3);
    y->setLabelFormat(QStringLiteral("%.1f"));
    c->addAxis(x, Qt::AlignBottom);
    c->addAxis(y, Qt::AlignLeft);
    for (QAbstractSeries* s : c->series()) {
      s->attachAxis(x);
      s->attachAxis(y);
    }
    styleAxes(c, palette());
    c->legend()->setVisible(false);  // legend_ below both charts instead
  };
  fill(nxView_, tr("N_x across the item"), profiles_.measuredNx, profiles_.templateNx, -1.0);
  fill(nzView_, tr("N_z across the item"), profiles_.measuredNz, profiles_.templateNz, 0.0);
  legend_->setVisible(shown);
  QStringList entries;
  for (auto it = profiles_.templateNx.cbegin(); it != profiles_.templateNx.cend(); ++it)
    entries << QStringLiteral("<span style=\"color:%1\">&#9473;&#9473;</span>&nbsp;%2")
                   .arg(templateColour(it.key()).name(), DistanceChart::displayName(it.key()).toHtmlEscaped());
  entries << QStringLiteral("<span style=\"color:%1\">&#9473;&#9473;</span>&nbsp;%2")
                 .arg(text.name(), tr("measured").toHtmlEscaped());
  legend_->setText(entries.join(QStringLiteral("&nbsp;&nbsp;&nbsp;")));
}

void ProfileChart::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && nxView_) rebuild();
  QWidget::changeEvent(event);
}

}  // namespace vigil::widgets
