#pragma once
// The normals' profile across the item against the three template profiles, like the
// thesis's figures: two small charts, N_x and N_z against the position across the item
// (−1 … +1), the measured profile as a thick line and each template dashed. The curves
// come from the engine; without them the chart says the engine gave none.

#include <QMap>
#include <QPointF>
#include <QString>
#include <QVector>
#include <QWidget>

class QChartView;
class QLabel;

namespace vigil::widgets {

struct ProfileSet {
  QVector<QPointF> measuredNx, measuredNz;  // (t, value), t across the item in [-1, 1]
  // Engine template name ("half-cylinder", "prism", "cuboid") → its curve.
  QMap<QString, QVector<QPointF>> templateNx, templateNz;
  bool isEmpty() const { return measuredNx.isEmpty() && measuredNz.isEmpty(); }
};

class ProfileChart : public QWidget {
  Q_OBJECT

 public:
  explicit ProfileChart(QWidget* parent = nullptr);

  void setProfiles(const ProfileSet& profiles);
  // No curves: `why` is shown instead (translated by the caller).
  void showNone(const QString& why);
  bool hasProfiles() const { return !profiles_.isEmpty(); }
  QString noneText() const;
  // Series drawn per chart (measured + templates), for tests: 0 = N_x, 1 = N_z.
  int seriesCount(int chart) const;

  static QColor templateColour(const QString& engineName);

  QSize sizeHint() const override { return {320, 170}; }
  QSize minimumSizeHint() const override { return {160, 70}; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuild();
  bool updateInPlace(const ProfileSet& profiles);

  ProfileSet profiles_;
  QString none_;
  QChartView* nxView_ = nullptr;
  QChartView* nzView_ = nullptr;
  QLabel* noneLabel_ = nullptr;
  QLabel* legend_ = nullptr;  // one row under both charts: the names never elide
};

}  // namespace vigil::widgets
