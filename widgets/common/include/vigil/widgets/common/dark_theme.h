#pragma once
// The workstation's dark theme (Fusion style with a dark palette): control rooms are dark,
// and a bright window next to the video walls dazzles the operators.

#include <QPalette>

class QApplication;

namespace vigil::widgets {

// The dark palette on its own (for tests and for widgets that want its colours).
QPalette darkPalette();

// Sets the Fusion style and darkPalette() on the whole application.
void applyDarkTheme(QApplication& app);

}  // namespace vigil::widgets
