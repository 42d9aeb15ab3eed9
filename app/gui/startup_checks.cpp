#include "startup_checks.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTemporaryFile>

#include <cstdio>

namespace vigil::gui {
namespace {

bool holdsNulBytes(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return false;
  return file.readAll().contains('\0');
}

}  // namespace

QString StartupChecks::dataFolderProblem() {
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  if (folder.isEmpty())
    return tr("no data folder: neither XDG_DATA_HOME nor HOME gives one; set XDG_DATA_HOME "
              "to a writable folder");
  const QString shown = QDir::toNativeSeparators(folder);
  if (!QDir().mkpath(folder))
    return tr("no writable data folder: %1 cannot be created (the incident log, zones and "
              "commissioning logs live there); make it writable or set XDG_DATA_HOME")
        .arg(shown);
  QTemporaryFile probe(QDir(folder).filePath(QStringLiteral(".write-check-XXXXXX")));
  if (!probe.open())
    return tr("no writable data folder: %1 cannot be written (%2; the incident log, zones and "
              "commissioning logs live there); make it writable or set XDG_DATA_HOME")
        .arg(shown, probe.errorString());
  return {};
}

QString StartupChecks::setAsideCorruptSettings() {
  const QString path = QSettings().fileName();
  if (!QFileInfo::exists(path)) return {};
  // Parsed from a copy: QSettings keeps files it has read in a cache and would not parse the
  // same path again, so its status() could miss the fault.
  bool corrupt = holdsNulBytes(path);
  if (!corrupt) {
    const QTemporaryDir scratch;
    const QString copy = scratch.filePath(QStringLiteral("settings.conf"));
    corrupt = scratch.isValid() && QFile::copy(path, copy) &&
              QSettings(copy, QSettings::IniFormat).status() == QSettings::FormatError;
  }
  if (!corrupt) return {};

  const QString aside =
      path + QStringLiteral(".corrupt-") +
      QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  if (!QFile::rename(path, aside) || QFileInfo::exists(path))
    return tr("the settings file %1 is corrupt and cannot be set aside: move it away by hand")
        .arg(QDir::toNativeSeparators(path));
  return tr("the settings file %1 was corrupt: set aside as %2; the default settings apply")
      .arg(QDir::toNativeSeparators(path), QDir::toNativeSeparators(aside));
}

void StartupChecks::tell(const QString& line, bool interactive, bool critical) {
  std::fprintf(stderr, "vigil: %s\n", line.toLocal8Bit().constData());
  std::fflush(stderr);
  if (!interactive) return;
  if (critical)
    QMessageBox::critical(nullptr, tr("Vigil cannot start"), line);
  else
    QMessageBox::warning(nullptr, tr("Vigil settings"), line);
}

}  // namespace vigil::gui
