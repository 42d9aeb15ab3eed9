#pragma once
// The rig's lights as the device reports them: one row per light with a state lamp and a
// toggle button, and an "All off" button. The panel only shows states and asks for
// changes (signals); whoever owns the LightController switches and then calls setStates()
// with the state read back, so the panel never shows a state the device did not confirm.

#include <QVector>
#include <QWidget>

class QLabel;
class QPushButton;
class QVBoxLayout;

namespace vigil::widgets {

class LightPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LightPanel(QWidget* parent = nullptr);

  // The states shown, one per light (light k at index k − 1).
  QVector<bool> states() const { return states_; }
  int lightCount() const { return static_cast<int>(states_.size()); }
  // The toggle button of light `light` (1-based), for tests and shortcuts; null if none.
  QPushButton* toggleButton(int light) const;
  QPushButton* allOffButton() const { return allOff_; }

 public slots:
  // The states read back from the device; rebuilds the rows when the count changes.
  void setStates(const QVector<bool>& states);

 signals:
  // The operator asked for light `light` (1-based) to be switched on or off.
  void toggleRequested(int light, bool on);
  void allOffRequested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Row {
    QLabel* lamp = nullptr;
    QPushButton* button = nullptr;
  };
  void rebuild(int count);
  void refresh();

  QVector<bool> states_;
  QVector<Row> rows_;
  QVBoxLayout* rowsLayout_ = nullptr;
  QLabel* empty_ = nullptr;
  QPushButton* allOff_ = nullptr;
};

}  // namespace vigil::widgets
