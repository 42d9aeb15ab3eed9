#pragma once
// Where a camera's danger zones live. A camera whose station entry names a zones file
// (zones_file, relative to the station file's folder or absolute) uses that file. Any other
// uses the default: <application data folder>/zones/<camera>.json, the camera's name made
// safe for a file name (anything but letters, digits, '-', '_' and '.' becomes '_', plus a
// short hash of the full name so two names never share a file). The technician's first save
// of such a camera's zones goes beside the station file instead (<station>.zones/<camera>.json),
// and the station file records it, so that the station's folder carries its zones. The file
// is the engine's "vigil-zones" JSON (engine/zones zone.h).

#include <QString>

#include "vigil/hw/station/station_config.h"
#include "vigil/zones/zone.h"

namespace vigil::gui {

QString zonesFilePath(const QString& camera);

// <application data folder>/<folder>/<camera made safe as above><suffix>: the per-camera
// files of commissioning (zones, VP check logs).
QString cameraDataFile(const QString& folder, const QString& camera, const QString& suffix);

struct ZonesLocation {
  QString file;      // where the zones are read from (absolute)
  bool named = false;  // the station entry names `file`
  // Where the commissioning's Save writes them: `file`, or, for a camera that names none in
  // a station read from a file, the file beside the station file...
  QString saveFile;
  // ...and what the station entry then records as its zones_file (relative to the station
  // file's folder); empty: nothing to record.
  QString toRecord;
};

// The zones file of `camera` in `station` (camera: one of station.cameras).
ZonesLocation zonesLocation(const hw::StationConfig& station, const hw::CameraConfig& camera);
// A camera not in any station file: the default file, read and written.
ZonesLocation defaultZonesLocation(const QString& camera);

// The zones the live alarms use for a camera, and why.
struct LiveZones {
  zones::CameraZones zones;
  bool fromFile = false;  // read from the file (else the source's own, or none)
  // Translated, one line: why the file is not used. A named file that is missing or cannot
  // be used leaves the camera without zones (the file is never touched); a default file that
  // cannot be used leaves the source's own.
  QString problem;
  // Translated, one line, for the station panel: "3 zones from platform4.json", the problem...
  QString summary;
};

// `fallback`: the source's own zones (the simulated station's band), its image size the
// stream's (zones from a file are scaled to it when set and different).
LiveZones chooseLiveZones(const zones::CameraZones& fallback, const ZonesLocation& where);

// chooseLiveZones on the default file of fallback.camera: its zones, *problem when the file
// cannot be used (kept for the callers of before station files named zones files).
zones::CameraZones preferSavedZones(const zones::CameraZones& fallback, QString* problem = nullptr);

}  // namespace vigil::gui
