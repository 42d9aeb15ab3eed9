#pragma once
// The names that come from the devices and the simulated scenes, as the operator reads
// them: translated when Vigil knows them, otherwise as the device reports them, made one
// harmless line (widgets::shownLine: controls visible, no bidi override, 200 characters).

#include <QString>

namespace vigil::gui {

QString displayName(const QString& name);

}  // namespace vigil::gui
