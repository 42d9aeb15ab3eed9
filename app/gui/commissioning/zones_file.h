#pragma once
// Where a camera's danger zones live: <application data folder>/zones/<camera>.json, the
// camera's name made safe for a file name (anything but letters, digits, '-', '_' and '.'
// becomes '_', plus a short hash of the full name so two names never share a file). The
// file is the engine's "vigil-zones" JSON (engine/zones zone.h).

#include <QString>

namespace vigil::gui {

QString zonesFilePath(const QString& camera);

}  // namespace vigil::gui
