#pragma once
// The thesis's template distances d of one analysis as a horizontal bar chart (QtCharts):
// one bar per template (half-cylinder, prism, cuboid), the lowest (the fitted shape)
// highlighted. It shows the engine's numbers; it computes none.

#include <QChartView>
#include <QMap>
#include <QString>

class QBarSet;
class QHorizontalBarSeries;
class QBarCategoryAxis;
class QValueAxis;

namespace vigil::widgets {

class DistanceChart : public QChartView {
  Q_OBJECT

 public:
  explicit DistanceChart(QWidget* parent = nullptr);

  // Template name (engine spelling) → d. Empty: no bars.
  void setDistances(const QMap<QString, double>& distances);
  QMap<QString, double> distances() const { return distances_; }
  // The template drawn as the best (lowest d); empty without distances.
  QString bestTemplate() const;
  // The translated name shown for an engine template name ("half-cylinder" → "demi-cylindre").
  static QString displayName(const QString& engineName);

  QSize sizeHint() const override { return {320, 150}; }
  QSize minimumSizeHint() const override { return {160, 70}; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuild();
  bool updateInPlace(const QMap<QString, double>& distances);

  QMap<QString, double> distances_;
  // What rebuild() drew (owned by the chart); null without bars.
  QBarSet* best_ = nullptr;
  QBarSet* others_ = nullptr;
  QValueAxis* values_ = nullptr;
};

}  // namespace vigil::widgets
