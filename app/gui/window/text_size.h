#pragma once
// Scalable text for long shifts and far-away screens: View ▸ Larger text (Ctrl++), Smaller
// text (Ctrl+-), Normal text size (from the menu: Alt+V, N). The scale (0.8 … 2.0, steps of 0.1)
// multiplies the application's font and is kept in the settings; applySaved() applies it
// at start, before any window exists. A change applies at once: headline type (the verdict,
// the zone status: widgets::HeadlineLabel) and the camera's messages follow it too.

#include "vigil/widgets/common/settings_entry.h"

#include <QObject>

class QAction;

namespace vigil::gui {

class TextSize : public QObject {
  Q_OBJECT

 public:
  static const widgets::SettingsEntry<double> kScale;
  static constexpr double kMin = 0.8, kMax = 2.0, kStep = 0.1;

  explicit TextSize(QObject* parent = nullptr);

  // The saved scale applied to the application's font (call once, before the windows).
  static void applySaved();
  static double scale();
  // Applies and saves `scale` (clamped to kMin … kMax).
  static void setScale(double scale);

  QAction* largerAction() const { return larger_; }
  QAction* smallerAction() const { return smaller_; }
  QAction* normalAction() const { return normal_; }
  void retranslate();

 private:
  void updateActions();

  QAction* larger_ = nullptr;
  QAction* smaller_ = nullptr;
  QAction* normal_ = nullptr;
};

}  // namespace vigil::gui
