#pragma once
// Which station the workstation opens (issue 14): the file given with --station, else the
// last one opened (File > Open station), else the built-in simulated station. The built-in
// one is a station file like any other: commissioned from its own pictures the first time
// (about a second per camera) and kept in <application data folder>/stations/, so later
// starts read it as they would read a real station's.

#include <QString>
#include <QStringList>
#include <optional>

#include "vigil/hw/station/station_config.h"

namespace vigil::gui {

struct StationChoice {
  hw::StationConfig config;
  QString file;          // the station file read (or written, for the built-in station)
  bool builtIn = false;  // the built-in simulated station
  QStringList notes;     // what the operator should know (a remembered file that failed...)
};

struct StationRequest {
  QString file;        // --station; empty: not given
  QString scene = QStringLiteral("station");
  quint32 seed = 1;    // the built-in station: its scene and first seed
  int cameras = 3;
};

// Throws InputError naming the file when a given --station file cannot be used (never for a
// remembered one: that falls back to the built-in station with a note).
StationChoice chooseStation(const StationRequest& request);

// The built-in simulated station's file for a scene and seed.
QString builtInStationFile(const QString& scene, quint32 seed, int cameras);

// File > Open station: remembered for the next start (QSettings "station/file").
void rememberStation(const QString& file);
QString rememberedStation();

}  // namespace vigil::gui
