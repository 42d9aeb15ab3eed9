#include "zones_file.h"

#include "vigil/hw/station/station_zones.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace vigil::gui {

namespace {

// The words of the live zones' choice (lupdate reads them through this context).
struct ZonesFile {
  Q_DECLARE_TR_FUNCTIONS(vigil::gui::ZonesFile)
};

QString safeName(const QString& camera) {
  QString safe;
  for (const QChar c : camera)
    safe += (c.isLetterOrNumber() && c.unicode() < 128) || c == u'-' || c == u'_' || c == u'.' ? c : u'_';
  safe = safe.left(64);
  const QByteArray hash = QCryptographicHash::hash(camera.toUtf8(), QCryptographicHash::Sha256).toHex().left(8);
  return safe + u'-' + QString::fromLatin1(hash);
}

}  // namespace

QString cameraDataFile(const QString& folder, const QString& camera, const QString& suffix) {
  const QString dir = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(folder);
  return QDir(dir).filePath(safeName(camera) + suffix);
}

QString zonesFilePath(const QString& camera) {
  return cameraDataFile(QStringLiteral("zones"), camera, QStringLiteral(".json"));
}

ZonesLocation defaultZonesLocation(const QString& camera) {
  ZonesLocation where;
  where.file = where.saveFile = zonesFilePath(camera);
  return where;
}

ZonesLocation zonesLocation(const hw::StationConfig& station, const hw::CameraConfig& camera) {
  const QString name = QString::fromStdString(camera.name);
  const std::string named = hw::resolvedZonesFile(station, camera);
  if (!named.empty()) {
    ZonesLocation where;
    where.file = where.saveFile = QFileInfo(QString::fromStdString(named)).absoluteFilePath();
    where.named = true;
    return where;
  }
  ZonesLocation where = defaultZonesLocation(name);
  if (station.path.empty()) return where;
  // Beside the station file, in a folder of its own name: two stations in one folder never
  // share a camera's zones.
  const QFileInfo stationFile(QString::fromStdString(station.path));
  where.toRecord = stationFile.completeBaseName() + QStringLiteral(".zones/") + safeName(name) + QStringLiteral(".json");
  where.saveFile = QFileInfo(stationFile.absoluteDir().filePath(where.toRecord)).absoluteFilePath();
  return where;
}

LiveZones chooseLiveZones(const zones::CameraZones& fallback, const ZonesLocation& where) {
  LiveZones out;
  const QString shown = QDir::toNativeSeparators(where.file);
  const QString camera = QString::fromStdString(fallback.camera);
  zones::CameraZones none;
  none.camera = fallback.camera;
  none.imageSize = fallback.imageSize;
  const auto own = [&] {
    const int n = static_cast<int>(fallback.zones.size());
    return n ? ZonesFile::tr("%n zone(s) of the source itself", nullptr, n) : ZonesFile::tr("no zones");
  };
  if (!QFileInfo::exists(where.file)) {
    if (where.named) {
      out.zones = none;
      out.problem = ZonesFile::tr("The station names the zones file %1 for camera %2, but it does not exist: no danger zones "
                       "are watched on it.")
                        .arg(shown, camera);
      out.summary = ZonesFile::tr("none: %1 is missing").arg(shown);
    } else {
      out.zones = fallback;
      out.summary = own();
    }
    return out;
  }
  try {
    zones::CameraZones saved = zones::loadZones(QDir::toNativeSeparators(where.file).toStdString());
    if (fallback.imageSize.width > 0 && saved.imageSize != fallback.imageSize) saved = saved.scaledTo(fallback.imageSize);
    saved.camera = fallback.camera;
    out.zones = saved;
    out.fromFile = true;
    out.summary = ZonesFile::tr("%n zone(s) from %1", nullptr, static_cast<int>(saved.zones.size())).arg(shown);
  } catch (const std::exception& e) {
    const QString why = QString::fromStdString(e.what());
    if (where.named) {
      out.zones = none;
      out.problem = ZonesFile::tr("The zones file %1 of camera %2 cannot be used (%3): no danger zones are watched on it; the "
                       "file is left as it is.")
                        .arg(shown, camera, why);
      out.summary = ZonesFile::tr("none: %1 cannot be used").arg(shown);
    } else {
      out.zones = fallback;
      out.problem = ZonesFile::tr("The zones file %1 of camera %2 cannot be used (%3): the file is left as it is.")
                        .arg(shown, camera, why);
      out.summary = own();
    }
  }
  return out;
}

zones::CameraZones preferSavedZones(const zones::CameraZones& fallback, QString* problem) {
  LiveZones chosen = chooseLiveZones(fallback, defaultZonesLocation(QString::fromStdString(fallback.camera)));
  if (problem && !chosen.problem.isEmpty()) *problem = chosen.problem;
  return chosen.zones;
}

}  // namespace vigil::gui
