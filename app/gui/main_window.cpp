#include "main_window.h"

#include "vigil/core/version.h"
#include "vigil/widgets/camera_view.h"
#include "vigil/widgets/light_panel.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QImageWriter>
#include <QKeySequence>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
#include <QStandardPaths>
#include <QStatusBar>

#include <chrono>

namespace vigil::gui {
namespace {

// Names that come from the devices and the simulated scenes, shown translated. Anything
// else (a real camera's URL or device path) is shown as the device reports it.
const char* const kDisplayNames[] = {
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "simulated station"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "station"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "board"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "knife"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "umbrella"),
};

QString displayName(const QString& name) {
  for (const char* known : kDisplayNames)
    if (name == QLatin1String(known)) return MainWindow::tr(known);
  return name;
}

}  // namespace

const QString MainWindow::kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString MainWindow::kStateKey = QStringLiteral("mainWindow/state");

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  cameraView_ = new widgets::CameraView(this);
  cameraView_->setObjectName(QStringLiteral("cameraView"));
  setCentralWidget(cameraView_);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

  createDocks();
  createActions();
  createMenus();
  createStatusBar();
  retranslate();
  resize(defaultSize());
}

void MainWindow::createDocks() {
  lightPanel_ = new widgets::LightPanel;
  lightsDock_ = new QDockWidget(this);
  lightsDock_->setObjectName(QStringLiteral("lightsDock"));
  lightsDock_->setWidget(lightPanel_);
  addDockWidget(Qt::RightDockWidgetArea, lightsDock_);
  connect(lightPanel_, &widgets::LightPanel::toggleRequested, this,
          &MainWindow::lightToggleRequested);
  connect(lightPanel_, &widgets::LightPanel::allOffRequested, this,
          &MainWindow::allLightsOffRequested);

  stationPanel_ = new widgets::StationPanel;
  stationDock_ = new QDockWidget(this);
  stationDock_->setObjectName(QStringLiteral("stationDock"));
  stationDock_->setWidget(stationPanel_);
  addDockWidget(Qt::RightDockWidgetArea, stationDock_);
  // The lights panel needs a few rows; the station panel takes the rest.
  resizeDocks({lightsDock_, stationDock_}, {270, 270}, Qt::Horizontal);
  resizeDocks({lightsDock_, stationDock_}, {150, 450}, Qt::Vertical);
}

void MainWindow::createActions() {
  saveScreenshotAction_ = new QAction(this);
  saveScreenshotAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  connect(saveScreenshotAction_, &QAction::triggered, this,
          &MainWindow::saveScreenshotInteractively);

  quitAction_ = new QAction(this);
  quitAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));
  quitAction_->setMenuRole(QAction::QuitRole);
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);

  fullScreenAction_ = new QAction(this);
  fullScreenAction_->setCheckable(true);
  fullScreenAction_->setShortcut(QKeySequence(Qt::Key_F11));
  connect(fullScreenAction_, &QAction::toggled, this, [this](bool on) {
    if (on)
      showFullScreen();
    else
      showNormal();
  });

  allOffAction_ = new QAction(this);
  allOffAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  allOffAction_->setEnabled(false);
  connect(allOffAction_, &QAction::triggered, this, &MainWindow::allLightsOffRequested);

  aboutAction_ = new QAction(this);
  aboutAction_->setMenuRole(QAction::AboutRole);
  connect(aboutAction_, &QAction::triggered, this, &MainWindow::about);
  aboutQtAction_ = new QAction(this);
  aboutQtAction_->setMenuRole(QAction::AboutQtRole);
  connect(aboutQtAction_, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createMenus() {
  fileMenu_ = menuBar()->addMenu(QString());
  fileMenu_->addAction(saveScreenshotAction_);
  fileMenu_->addSeparator();
  fileMenu_->addAction(quitAction_);

  viewMenu_ = menuBar()->addMenu(QString());
  viewMenu_->addAction(lightsDock_->toggleViewAction());
  viewMenu_->addAction(stationDock_->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(fullScreenAction_);

  lightsMenu_ = menuBar()->addMenu(QString());
  lightsSeparator_ = lightsMenu_->addSeparator();
  lightsMenu_->addAction(allOffAction_);

  helpMenu_ = menuBar()->addMenu(QString());
  helpMenu_->addAction(aboutAction_);
  helpMenu_->addAction(aboutQtAction_);
}

void MainWindow::createStatusBar() {
  sourceStatus_ = new QLabel(this);
  fpsStatus_ = new QLabel(this);
  frameStatus_ = new QLabel(this);
  lightsStatus_ = new QLabel(this);
  for (QLabel* label : {sourceStatus_, fpsStatus_, frameStatus_, lightsStatus_}) {
    label->setContentsMargins(6, 0, 6, 0);
    statusBar()->addPermanentWidget(label);
  }
}

void MainWindow::retranslate() {
  fileMenu_->setTitle(tr("&File"));
  viewMenu_->setTitle(tr("&View"));
  lightsMenu_->setTitle(tr("&Lights"));
  helpMenu_->setTitle(tr("&Help"));

  saveScreenshotAction_->setText(tr("Save &screenshot…"));
  saveScreenshotAction_->setStatusTip(tr("Save a picture of the whole window"));
  quitAction_->setText(tr("&Quit"));
  quitAction_->setStatusTip(tr("Switch the lights off and quit"));
  fullScreenAction_->setText(tr("&Full screen"));
  allOffAction_->setText(tr("&All off"));
  allOffAction_->setStatusTip(tr("Switch every light off"));
  aboutAction_->setText(tr("&About Vigil"));
  aboutQtAction_->setText(tr("About &Qt"));

  lightsDock_->setWindowTitle(tr("Lights"));
  stationDock_->setWindowTitle(tr("Station"));
  lightsDock_->toggleViewAction()->setText(tr("&Lights panel"));
  stationDock_->toggleViewAction()->setText(tr("&Station panel"));

  rebuildLightActions(static_cast<int>(lightStates_.size()));
  updateTitle();

  const QLocale locale;
  if (!sourceError_.isEmpty())
    sourceStatus_->setText(tr("Camera: failed"));
  else if (connected_)
    sourceStatus_->setText(tr("Camera: %1").arg(displayName(info_.sourceName)));
  else
    sourceStatus_->setText(tr("Camera: connecting…"));
  fpsStatus_->setText(hasFrame_ ? tr("%1 fps").arg(locale.toString(meter_.fps(), 'f', 1))
                                : tr("— fps"));
  frameStatus_->setText(hasFrame_ ? tr("Frame %1").arg(lastSequence_) : tr("Frame —"));
  updateLightsStatus();
}

void MainWindow::updateTitle() {
  if (connected_)
    setWindowTitle(tr("Vigil — %1").arg(displayName(info_.sourceName)));
  else
    setWindowTitle(tr("Vigil"));
}

void MainWindow::rebuildLightActions(int count) {
  if (count != lightActions_.size()) {
    qDeleteAll(lightActions_);
    lightActions_.clear();
    for (int k = 1; k <= count; ++k) {
      auto* action = new QAction(this);
      action->setCheckable(true);
      if (k <= 9) action->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_0 + k)));
      // Like the panel, the action shows the confirmed state: it asks for the opposite and
      // waits for showLightStates().
      connect(action, &QAction::triggered, this, [this, k, action] {
        const bool on = k <= lightStates_.size() && lightStates_[k - 1];
        action->setChecked(on);
        emit lightToggleRequested(k, !on);
      });
      lightsMenu_->insertAction(lightsSeparator_, action);
      lightActions_.push_back(action);
    }
  }
  for (int k = 0; k < lightActions_.size(); ++k) {
    lightActions_[k]->setText(tr("Light &%1").arg(k + 1));
    lightActions_[k]->setChecked(k < lightStates_.size() && lightStates_[k]);
  }
  allOffAction_->setEnabled(count > 0);
}

void MainWindow::updateLightsStatus() {
  if (lightStates_.isEmpty()) {
    lightsStatus_->setText(tr("Lights: —"));
    return;
  }
  QStringList parts;
  for (int k = 0; k < lightStates_.size(); ++k)
    parts << (lightStates_[k] ? tr("%1 on").arg(k + 1) : tr("%1 off").arg(k + 1));
  lightsStatus_->setText(tr("Lights: %1").arg(parts.join(QStringLiteral(" · "))));
}

QString MainWindow::statusText(const QString& key) const {
  if (key == QLatin1String("source")) return sourceStatus_->text();
  if (key == QLatin1String("fps")) return fpsStatus_->text();
  if (key == QLatin1String("frame")) return frameStatus_->text();
  if (key == QLatin1String("lights")) return lightsStatus_->text();
  return {};
}

void MainWindow::showStation(const widgets::StationInfo& info) {
  info_ = info;
  connected_ = true;
  sourceError_.clear();
  widgets::StationInfo shown = info;
  shown.sourceName = displayName(info.sourceName);
  shown.scene = displayName(info.scene);
  stationPanel_->setInfo(shown);
  statusBar()->showMessage(tr("Connected to %1").arg(shown.sourceName), 5000);
  retranslate();
}

void MainWindow::showFrame(const QImage& image, quint64 sequence, qint64 exposureNs) {
  cameraView_->setImage(image);
  meter_.addFrame(widgets::FrameRateMeter::Clock::time_point(
      std::chrono::duration_cast<widgets::FrameRateMeter::Clock::duration>(
          std::chrono::nanoseconds(exposureNs))));
  lastSequence_ = sequence;
  hasFrame_ = true;
  const QLocale locale;
  fpsStatus_->setText(tr("%1 fps").arg(locale.toString(meter_.fps(), 'f', 1)));
  frameStatus_->setText(tr("Frame %1").arg(sequence));
  emit frameAccepted();
}

void MainWindow::showLightStates(const QVector<bool>& states) {
  const bool countChanged = states.size() != lightStates_.size();
  lightStates_ = states;
  lightPanel_->setStates(states);
  rebuildLightActions(static_cast<int>(states.size()));
  if (countChanged) retranslate();
  updateLightsStatus();
}

void MainWindow::showSourceError(const QString& message) {
  sourceError_ = message;
  cameraView_->clear();
  meter_.reset();
  hasFrame_ = false;
  retranslate();
  statusBar()->showMessage(tr("Camera failed: %1").arg(message));
}

void MainWindow::showLightError(const QString& message) {
  statusBar()->showMessage(tr("Lights: %1").arg(message), 10000);
}

bool MainWindow::restoreSettings(const QSettings& settings) {
  const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
  const QByteArray state = settings.value(kStateKey).toByteArray();
  const bool geometryOk = !geometry.isEmpty() && restoreGeometry(geometry);
  if (!geometryOk) resize(defaultSize());
  const bool stateOk = !state.isEmpty() && restoreState(state, kStateVersion);
  return geometryOk && stateOk;
}

void MainWindow::saveSettings(QSettings& settings) const {
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState(kStateVersion));
}

QImage MainWindow::screenshot() { return grab().toImage(); }

bool MainWindow::saveScreenshot(const QString& path, QString* error) {
  const QImage image = screenshot();
  QImageWriter writer(path);
  if (writer.format().isEmpty()) writer.setFormat("png");
  if (image.isNull() || !writer.write(image)) {
    if (error)
      *error = tr("cannot write the screenshot to %1: %2")
                   .arg(QDir::toNativeSeparators(path), writer.errorString());
    return false;
  }
  return true;
}

void MainWindow::saveScreenshotInteractively() {
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::PicturesLocation);
  const QString name =
      QStringLiteral("vigil-%1.png")
          .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save screenshot"), QDir(folder).filePath(name), tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  QString error;
  if (saveScreenshot(path, &error))
    statusBar()->showMessage(tr("Screenshot saved to %1").arg(QDir::toNativeSeparators(path)),
                             5000);
  else
    QMessageBox::warning(this, tr("Save screenshot"), error);
}

void MainWindow::about() {
  QMessageBox::about(
      this, tr("About Vigil"),
      tr("<h3>Vigil %1</h3>"
         "<p>The CCTV control room workstation: the live camera, its lights and, soon, "
         "the analyses of what people carry.</p>"
         "<p>Connected to: %2</p>")
          .arg(QString::fromLatin1(vigil::versionString()),
               connected_ ? displayName(info_.sourceName).toHtmlEscaped() : tr("nothing")));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (savesSettingsOnClose_) {
    QSettings settings;
    saveSettings(settings);
  }
  event->accept();
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && fileMenu_) retranslate();
  if (event->type() == QEvent::WindowStateChange && fullScreenAction_) {
    const QSignalBlocker blocker(fullScreenAction_);
    fullScreenAction_->setChecked(isFullScreen());
  }
  QMainWindow::changeEvent(event);
}

}  // namespace vigil::gui
