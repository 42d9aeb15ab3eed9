#include "station_choice.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

#include "vigil/core/error.h"
#include "vigil/hw/station/simulated_station.h"

namespace vigil::gui {
namespace {

const char* const kRememberedKey = "station/file";

hw::StationConfig load(const QString& file) { return hw::loadStationConfig(QDir::toNativeSeparators(file).toStdString()); }

}  // namespace

QString builtInStationFile(const QString& scene, quint32 seed, int cameras) {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("stations/simulated-%1-seed%2-%3cams.json").arg(scene).arg(seed).arg(cameras));
}

void rememberStation(const QString& file) {
  QSettings().setValue(QLatin1String(kRememberedKey), QFileInfo(file).absoluteFilePath());
}

QString rememberedStation() { return QSettings().value(QLatin1String(kRememberedKey)).toString(); }

StationChoice chooseStation(const StationRequest& request) {
  StationChoice choice;
  if (!request.file.isEmpty()) {
    choice.config = load(request.file);
    choice.file = request.file;
    return choice;
  }
  const QString remembered = rememberedStation();
  if (!remembered.isEmpty()) {
    try {
      choice.config = load(remembered);
      choice.file = remembered;
      return choice;
    } catch (const InputError& e) {
      choice.notes << QCoreApplication::translate("vigil::gui::StationChoice",
                                                  "the last station opened cannot be used (%1): the built-in "
                                                  "simulated station is open instead")
                          .arg(QString::fromStdString(e.what()));
    }
  }
  choice.builtIn = true;
  choice.file = builtInStationFile(request.scene, request.seed, request.cameras);
  if (QFileInfo::exists(choice.file)) {
    try {
      choice.config = load(choice.file);
      return choice;
    } catch (const InputError&) {
      // Written by another Vigil, or damaged: commissioned again below.
    }
  }
  hw::SimulatedStationRequest sim;
  sim.scene = request.scene.toStdString();
  sim.seed = request.seed;
  sim.cameras = request.cameras;
  choice.config = hw::simulatedStation(sim);
  try {
    QDir().mkpath(QFileInfo(choice.file).absolutePath());
    hw::saveStationConfig(choice.config, choice.file.toStdString());
  } catch (const OutputError& e) {
    choice.notes << QCoreApplication::translate("vigil::gui::StationChoice",
                                                "the built-in station's file cannot be kept (%1): it is "
                                                "commissioned again at every start")
                        .arg(QString::fromStdString(e.what()));
  }
  choice.config.path = choice.file.toStdString();
  return choice;
}

}  // namespace vigil::gui
