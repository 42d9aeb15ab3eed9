#include "zones_file.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace vigil::gui {

QString cameraDataFile(const QString& folder, const QString& camera, const QString& suffix) {
  QString safe;
  for (const QChar c : camera)
    safe += (c.isLetterOrNumber() && c.unicode() < 128) || c == u'-' || c == u'_' || c == u'.' ? c : u'_';
  safe = safe.left(64);
  const QByteArray hash = QCryptographicHash::hash(camera.toUtf8(), QCryptographicHash::Sha256).toHex().left(8);
  const QString dir = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(folder);
  return QDir(dir).filePath(safe + u'-' + QString::fromLatin1(hash) + suffix);
}

QString zonesFilePath(const QString& camera) {
  return cameraDataFile(QStringLiteral("zones"), camera, QStringLiteral(".json"));
}

zones::CameraZones preferSavedZones(const zones::CameraZones& fallback, QString* problem) {
  const QString path = zonesFilePath(QString::fromStdString(fallback.camera));
  if (!QFileInfo::exists(path)) return fallback;
  try {
    zones::CameraZones saved = zones::loadZones(QDir::toNativeSeparators(path).toStdString());
    if (fallback.imageSize.width > 0 && saved.imageSize != fallback.imageSize) saved = saved.scaledTo(fallback.imageSize);
    saved.camera = fallback.camera;
    return saved;
  } catch (const std::exception& e) {
    if (problem) *problem = QStringLiteral("%1: %2").arg(QFileInfo(path).fileName(), QString::fromUtf8(e.what()));
    return fallback;
  }
}

}  // namespace vigil::gui
