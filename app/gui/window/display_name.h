#pragma once
// The names that come from the devices and the simulated scenes, as the operator reads
// them: translated when Vigil knows them, as the device reports them otherwise.

#include <QString>

namespace vigil::gui {

QString displayName(const QString& name);

}  // namespace vigil::gui
