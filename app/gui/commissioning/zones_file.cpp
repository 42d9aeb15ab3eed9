#include "zones_file.h"

#include <QCryptographicHash>
#include <QDir>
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

}  // namespace vigil::gui
