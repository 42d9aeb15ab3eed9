#pragma once
// The normal maps of an analysis, side by side in false colour with a legend under each:
// N_x (−1 … +1), N_y with three or more lights, N_z (0 … 1) and the albedo. It shows the
// maps the engine computed (vigil::NormalMap); it computes nothing but the display colours.

#include "vigil/photometric/normal_map.h"
#include "vigil/widgets/common/false_colour.h"

#include <QImage>
#include <QString>
#include <QVector>
#include <QWidget>

class QLabel;
class QHBoxLayout;

namespace vigil::widgets {

class MapPanel;

class NormalMapView : public QWidget {
  Q_OBJECT

 public:
  explicit NormalMapView(QWidget* parent = nullptr);

  // Shows the maps of `map` (copied). An empty map clears the view.
  void setNormalMap(const vigil::NormalMap& map);
  // Back to the placeholder text (no maps).
  void clear();
  bool hasMaps() const { return hasMaps_; }
  // A line shown above the maps ("Region 200 × 160 · 92 % valid").
  void setCaption(const QString& text);
  QString caption() const;
  // The placeholder shown without maps ("No analysis yet", a failure...).
  void setPlaceholder(const QString& text);
  QString placeholder() const { return placeholder_; }

  // For tests: the panels shown, their titles and false-colour images.
  int panelCount() const;
  QString panelTitle(int index) const;
  QImage panelImage(int index) const;

  QSize sizeHint() const override { return {720, 260}; }
  QSize minimumSizeHint() const override { return {220, 150}; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuild();

  vigil::NormalMap map_;
  bool hasMaps_ = false;
  QString placeholder_;
  QLabel* caption_ = nullptr;
  QLabel* placeholderLabel_ = nullptr;
  QWidget* panelsBox_ = nullptr;
  QHBoxLayout* panelsLayout_ = nullptr;
  QVector<MapPanel*> panels_;
};

}  // namespace vigil::widgets
