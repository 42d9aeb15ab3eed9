#pragma once
// Where a camera's danger zones live: <application data folder>/zones/<camera>.json, the
// camera's name made safe for a file name (anything but letters, digits, '-', '_' and '.'
// becomes '_', plus a short hash of the full name so two names never share a file). The
// file is the engine's "vigil-zones" JSON (engine/zones zone.h).

#include <QString>

#include "vigil/zones/zone.h"

namespace vigil::gui {

QString zonesFilePath(const QString& camera);

// <application data folder>/<folder>/<camera made safe as above><suffix>: the per-camera
// files of commissioning (zones, VP check logs).
QString cameraDataFile(const QString& folder, const QString& camera, const QString& suffix);

// The zones the live alarms use for a camera: its saved zones file when there is one
// (scaled to `fallback.imageSize` when that is set and differs), else `fallback` (the
// source's own zones, such as the simulated station's band). A file that cannot be used is
// ignored with its reason in *problem (when given).
zones::CameraZones preferSavedZones(const zones::CameraZones& fallback, QString* problem = nullptr);

}  // namespace vigil::gui
