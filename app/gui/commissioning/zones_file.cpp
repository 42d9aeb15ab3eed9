#include "zones_file.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace vigil::gui {

QString zonesFilePath(const QString& camera) {
  QString safe;
  for (const QChar c : camera)
    safe += (c.isLetterOrNumber() && c.unicode() < 128) || c == u'-' || c == u'_' || c == u'.' ? c : u'_';
  safe = safe.left(64);
  const QByteArray hash = QCryptographicHash::hash(camera.toUtf8(), QCryptographicHash::Sha256).toHex().left(8);
  const QString folder = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("zones"));
  return QDir(folder).filePath(safe + u'-' + QString::fromLatin1(hash) + QStringLiteral(".json"));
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
