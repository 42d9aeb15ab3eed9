#pragma once
// A label in headline type: bold, `factor` times the application's font. It follows the
// application's font when that changes (View ▸ Larger text), so the verdict and the zone
// status grow with the rest of the screen without a restart.

#include <QLabel>

namespace vigil::widgets {

class HeadlineLabel : public QLabel {
  Q_OBJECT

 public:
  explicit HeadlineLabel(double factor, QWidget* parent = nullptr);

 private:
  void followApplicationFont();

  double factor_;
};

}  // namespace vigil::widgets
