#include "open_station.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QProcess>

#include "station_choice.h"
#include "vigil/hw/station/station_config.h"

namespace vigil::gui {

namespace {
// The strings' context for lupdate (a function has none of its own).
struct OpenStation {
  Q_DECLARE_TR_FUNCTIONS(vigil::gui::OpenStation)
};
}  // namespace

bool openStationAndRestart(QWidget* parent, const QStringList& extraArguments) {
  const QString start = rememberedStation().isEmpty() ? QString() : QFileInfo(rememberedStation()).absolutePath();
  const QString file = QFileDialog::getOpenFileName(parent, OpenStation::tr("Open station"), start,
                                                    OpenStation::tr("Station files (*.json);;All files (*)"));
  if (file.isEmpty()) return false;
  hw::StationConfig config;
  try {
    config = hw::loadStationConfig(file.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::warning(parent, OpenStation::tr("Open station"), QString::fromStdString(e.what()));
    return false;
  }
  QString question = OpenStation::tr(
      "Vigil starts again on this station (%n camera(s)): the lights go off and you log in again.", nullptr,
      static_cast<int>(config.cameras.size()));
  const std::vector<std::string> problems = config.problems();
  if (!problems.empty())
    question += QLatin1String("\n\n") + OpenStation::tr("Cameras that cannot run:") + QLatin1Char('\n') +
                QString::fromStdString(problems.front()) +
                (problems.size() > 1 ? QStringLiteral(" (+%1)").arg(problems.size() - 1) : QString());
  if (QMessageBox::question(parent, OpenStation::tr("Open station"), question,
                            QMessageBox::Ok | QMessageBox::Cancel) != QMessageBox::Ok)
    return false;
  rememberStation(file);
  QStringList arguments = extraArguments;
  arguments << QStringLiteral("--station") << QFileInfo(file).absoluteFilePath();
  if (!QProcess::startDetached(QCoreApplication::applicationFilePath(), arguments)) {
    QMessageBox::warning(parent, OpenStation::tr("Open station"),
                         OpenStation::tr("Vigil could not start again; the station opens at the next start."));
    return false;
  }
  return true;
}

}  // namespace vigil::gui
