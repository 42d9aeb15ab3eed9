#include "camera_lights_tab.h"

#include "sequence_panel.h"
#include "station_document.h"

#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/common/image_conversion.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace vigil::gui {

namespace {

// Merge keys of the undo stack: one step per field turned.
enum Key { KeySimSeed = 1, KeyUsb, KeyFps, KeySettle, KeyWatchdog, KeyAim, KeyCells = 1000 };

QDoubleSpinBox* metresBox(QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(-100.0, 100.0);
  box->setDecimals(2);
  box->setSingleStep(0.05);
  return box;
}

void setLabel(QFormLayout* form, QWidget* field, const QString& text, QWidget* buddy = nullptr) {
  if (auto* label = qobject_cast<QLabel*>(form->labelForField(field))) {
    label->setText(text);
    label->setBuddy(buddy ? buddy : field);  // the mnemonic focuses the field
  }
}

}  // namespace

CameraLightsTab::CameraLightsTab(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("cameraLightsTab"));
  // Source.
  sourceGroup_ = new QGroupBox(this);
  sourceKind_ = new QComboBox(sourceGroup_);
  for (hw::SourceKind k : {hw::SourceKind::Sim, hw::SourceKind::Usb, hw::SourceKind::Url, hw::SourceKind::VideoFile,
                           hw::SourceKind::Folder})
    sourceKind_->addItem(QString(), static_cast<int>(k));
  simScene_ = new QComboBox(sourceGroup_);
  for (const char* scene : {"station", "board", "knife", "umbrella", "furniture"})
    simScene_->addItem(QString::fromLatin1(scene), QString::fromLatin1(scene));
  simSeed_ = new QSpinBox(sourceGroup_);
  simSeed_->setRange(0, 1000000);
  usbIndex_ = new QSpinBox(sourceGroup_);
  usbIndex_->setRange(0, 63);
  location_ = new QLineEdit(sourceGroup_);
  browse_ = new QPushButton(sourceGroup_);
  auto* locationRow = new QWidget(sourceGroup_);
  auto* locationLayout = new QHBoxLayout(locationRow);
  locationLayout->setContentsMargins(0, 0, 0, 0);
  locationLayout->addWidget(location_, 1);
  locationLayout->addWidget(browse_);
  fps_ = new QDoubleSpinBox(sourceGroup_);
  fps_->setRange(1.0, 120.0);
  fps_->setDecimals(1);
  testSource_ = new QPushButton(sourceGroup_);
  testSource_->setObjectName(QStringLiteral("testSource"));
  sourceResult_ = new QLabel(sourceGroup_);
  sourceResult_->setWordWrap(true);
  sourceResult_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  preview_ = new widgets::CameraView(sourceGroup_);
  preview_->setMinimumSize(240, 180);
  preview_->setMaximumHeight(220);
  preview_->hide();  // until a test shows a frame
  sourceForm_ = new QFormLayout(sourceGroup_);
  sourceForm_->addRow(new QLabel(sourceGroup_), sourceKind_);
  sourceForm_->addRow(new QLabel(sourceGroup_), simScene_);
  sourceForm_->addRow(new QLabel(sourceGroup_), simSeed_);
  sourceForm_->addRow(new QLabel(sourceGroup_), usbIndex_);
  sourceForm_->addRow(new QLabel(sourceGroup_), locationRow);
  sourceForm_->addRow(new QLabel(sourceGroup_), fps_);
  sourceForm_->addRow(testSource_);
  sourceForm_->addRow(sourceResult_);
  sourceForm_->addRow(preview_);

  // Lights.
  lightsGroup_ = new QGroupBox(this);
  lightsKind_ = new QComboBox(lightsGroup_);
  for (hw::LightsKind k : {hw::LightsKind::Sim, hw::LightsKind::Dcttech, hw::LightsKind::None})
    lightsKind_->addItem(QString(), static_cast<int>(k));
  findBoards_ = new QPushButton(lightsGroup_);
  boards_ = new QComboBox(lightsGroup_);
  boardsResult_ = new QLabel(lightsGroup_);
  boardsResult_->setWordWrap(true);
  relayGrid_ = new QGridLayout;
  relayResult_ = new QLabel(lightsGroup_);
  relayResult_->setWordWrap(true);
  table_ = new QTableWidget(0, ColumnCount, lightsGroup_);
  table_->setObjectName(QStringLiteral("lightPlacements"));
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setMinimumHeight(120);
  addLight_ = new QPushButton(lightsGroup_);
  removeLight_ = new QPushButton(lightsGroup_);
  auto* boardRow = new QHBoxLayout;
  boardRow->addWidget(findBoards_);
  boardRow->addWidget(boards_, 1);
  auto* lightButtons = new QHBoxLayout;
  lightButtons->addWidget(addLight_);
  lightButtons->addWidget(removeLight_);
  lightButtons->addStretch(1);
  auto* lightsLayout = new QVBoxLayout(lightsGroup_);
  lightsLayout->addWidget(lightsKind_);
  lightsLayout->addLayout(boardRow);
  lightsLayout->addWidget(boardsResult_);
  lightsLayout->addLayout(relayGrid_);
  lightsLayout->addWidget(relayResult_);
  lightsLayout->addWidget(table_);
  lightsLayout->addLayout(lightButtons);

  // Timing.
  timingGroup_ = new QGroupBox(this);
  settle_ = new QSpinBox(timingGroup_);
  settle_->setRange(0, 5000);
  settle_->setSingleStep(10);
  watchdog_ = new QSpinBox(timingGroup_);
  watchdog_->setRange(100, 60000);
  watchdog_->setSingleStep(100);
  aimDistance_ = new QDoubleSpinBox(timingGroup_);
  aimDistance_->setRange(0.0, 100.0);
  aimDistance_->setDecimals(2);
  calibrateTiming_ = new QPushButton(timingGroup_);
  calibrateTiming_->setObjectName(QStringLiteral("calibrateTiming"));
  timingResult_ = new QLabel(timingGroup_);
  timingResult_->setObjectName(QStringLiteral("timingResult"));
  timingResult_->setWordWrap(true);
  auto* timingForm = new QFormLayout(timingGroup_);
  timingForm->addRow(new QLabel(timingGroup_), settle_);
  timingForm->addRow(new QLabel(timingGroup_), watchdog_);
  timingForm->addRow(new QLabel(timingGroup_), aimDistance_);
  timingForm->addRow(calibrateTiming_);
  timingForm->addRow(timingResult_);
  problems_ = new QLabel(this);
  problems_->setWordWrap(true);
  problems_->setStyleSheet(QStringLiteral("color: #ff6b6b;"));

  sequence_ = new SequencePanel(this);

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->addWidget(problems_);
  leftLayout->addWidget(sourceGroup_);
  leftLayout->addWidget(lightsGroup_);
  leftLayout->addWidget(timingGroup_);
  leftLayout->addStretch(1);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(left);
  scroll->setWidgetResizable(true);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(scroll, 2);
  layout->addWidget(sequence_, 3);

  connect(sourceKind_, &QComboBox::activated, this, &CameraLightsTab::sourceKindChosen);
  connect(simScene_, &QComboBox::activated, this, [this] {
    edit(tr("simulated scene"), -1, [this](hw::CameraConfig& c) { c.source.sim.scene = simScene_->currentData().toString().toStdString(); });
  });
  connect(simSeed_, &QSpinBox::valueChanged, this, [this](int v) {
    edit(tr("simulated seed"), KeySimSeed, [v](hw::CameraConfig& c) { c.source.sim.seed = static_cast<std::uint32_t>(v); });
  });
  connect(usbIndex_, &QSpinBox::valueChanged, this, [this](int v) {
    edit(tr("USB camera index"), KeyUsb, [v](hw::CameraConfig& c) { c.source.usbIndex = v; });
  });
  connect(location_, &QLineEdit::editingFinished, this, [this] {
    const std::string where = location_->text().trimmed().toStdString();
    edit(tr("source location"), -1, [where](hw::CameraConfig& c) { c.source.location = where; });
  });
  connect(browse_, &QPushButton::clicked, this, [this] {
    if (!hasCamera()) return;
    const bool folder = camera().source.kind == hw::SourceKind::Folder;
    const QString chosen = folder ? QFileDialog::getExistingDirectory(this, tr("Image folder"), location_->text())
                                  : QFileDialog::getOpenFileName(this, tr("Video file"), location_->text());
    if (chosen.isEmpty()) return;
    location_->setText(chosen);
    emit location_->editingFinished();
  });
  connect(fps_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    edit(tr("frame rate"), KeyFps, [v](hw::CameraConfig& c) { c.source.fps = v; });
  });
  connect(testSource_, &QPushButton::clicked, this, &CameraLightsTab::testSource);
  connect(&sourceWatcher_, &QFutureWatcher<SourceTest>::finished, this, &CameraLightsTab::sourceDone);
  connect(lightsKind_, &QComboBox::activated, this, [this] {
    const auto kind = static_cast<hw::LightsKind>(lightsKind_->currentData().toInt());
    edit(tr("lights"), -1, [kind](hw::CameraConfig& c) {
      c.lights.kind = kind;
      if (kind == hw::LightsKind::Dcttech && c.lights.relays.empty())
        for (std::size_t k = 0; k < c.placements.size(); ++k) c.lights.relays.push_back(static_cast<int>(k) + 1);
    });
  });
  connect(findBoards_, &QPushButton::clicked, this, &CameraLightsTab::findBoards);
  connect(&boardsWatcher_, &QFutureWatcher<RelayScan>::finished, this, &CameraLightsTab::boardsDone);
  connect(boards_, &QComboBox::activated, this, [this] {
    const std::string serial = boards_->currentData().toString().toStdString();
    edit(tr("relay board"), -1, [serial](hw::CameraConfig& c) {
      c.lights.kind = hw::LightsKind::Dcttech;
      c.lights.serial = serial;
      if (c.lights.relays.empty())
        for (std::size_t k = 0; k < c.placements.size(); ++k) c.lights.relays.push_back(static_cast<int>(k) + 1);
    });
    rebuildRelayButtons();
  });
  connect(&relayWatcher_, &QFutureWatcher<QString>::finished, this, [this] {
    const QString error = relayWatcher_.result();
    for (QPushButton* b : relayButtons_) b->setEnabled(true);
    setText(relayResult_, &relayText_, error.isEmpty() ? relayText_ : tr("Relay test failed: %1").arg(error), !error.isEmpty());
    emit relayTested();
  });
  connect(addLight_, &QPushButton::clicked, this, &CameraLightsTab::addLight);
  connect(removeLight_, &QPushButton::clicked, this, &CameraLightsTab::removeLight);
  // Calibrate timing: each light switched several times, the first frame that shows it
  // found; the settle time it gives is set (an undoable edit like any other).
  connect(calibrateTiming_, &QPushButton::clicked, this, [this] {
    if (!hasCamera() || timingWatcher_.isRunning()) return;
    calibrateTiming_->setEnabled(false);
    timingResult_->setText(tr("Switching each light several times…"));
    const hw::CameraConfig c = camera();
    hw::RigDevices devices;
    devices.usb = usb_;
    timingWatcher_.setFuture(QtConcurrent::run([c, devices] { return runTimingCalibration(c, devices, std::nullopt); }));
  });
  connect(&timingWatcher_, &QFutureWatcher<TimingTest>::finished, this, &CameraLightsTab::timingDone);
  connect(settle_, &QSpinBox::valueChanged, this, [this](int v) {
    edit(tr("settle time"), KeySettle, [v](hw::CameraConfig& c) { c.settleMs = v; });
  });
  connect(watchdog_, &QSpinBox::valueChanged, this, [this](int v) {
    edit(tr("watchdog"), KeyWatchdog, [v](hw::CameraConfig& c) { c.watchdogMs = v; });
  });
  connect(aimDistance_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    edit(tr("aim distance"), KeyAim, [v](hw::CameraConfig& c) { c.aimDistanceM = v; });
  });
  retranslate();
  refresh();
}

CameraLightsTab::~CameraLightsTab() {
  sourceWatcher_.waitForFinished();
  boardsWatcher_.waitForFinished();
  relayWatcher_.waitForFinished();
  timingWatcher_.waitForFinished();
}

void CameraLightsTab::retranslate() {
  sourceGroup_->setTitle(tr("Camera"));
  sourceKind_->setItemText(0, tr("Simulated camera"));
  sourceKind_->setItemText(1, tr("USB camera"));
  sourceKind_->setItemText(2, tr("Network stream (RTSP or HTTP URL)"));
  sourceKind_->setItemText(3, tr("Video file"));
  sourceKind_->setItemText(4, tr("Image folder"));
  setLabel(sourceForm_, sourceKind_, tr("&Source:"));
  setLabel(sourceForm_, simScene_, tr("Scene:"));
  setLabel(sourceForm_, simSeed_, tr("Seed:"));
  setLabel(sourceForm_, usbIndex_, tr("Camera index:"));
  setLabel(sourceForm_, location_->parentWidget(), tr("Location:"), location_);
  setLabel(sourceForm_, fps_, tr("Frame rate:"));
  location_->setPlaceholderText(tr("rtsp://camera/stream, a file or a folder"));
  browse_->setText(tr("&Browse…"));
  fps_->setSuffix(tr(" fps"));
  testSource_->setText(tr("&Test camera"));
  testSource_->setToolTip(tr("Open the camera for two seconds (no lights) and count its frames"));
  lightsGroup_->setTitle(tr("Lights"));
  lightsKind_->setItemText(0, tr("Simulated lights"));
  lightsKind_->setItemText(1, tr("Relay board (dcttech USB)"));
  lightsKind_->setItemText(2, tr("No lights"));
  findBoards_->setText(tr("&Find relay boards"));
  table_->setHorizontalHeaderLabels({tr("Relay"), tr("Position x"), tr("Position y"), tr("Position z"), tr("Aim x"),
                                     tr("Aim y"), tr("Aim z")});
  table_->setToolTip(tr("Metres in the camera's frame: x right, y up, z towards the viewer (in front of the camera is negative z)"));
  addLight_->setText(tr("&Add light"));
  removeLight_->setText(tr("Remove last light"));
  timingGroup_->setTitle(tr("Timing"));
  setLabel(qobject_cast<QFormLayout*>(timingGroup_->layout()), settle_, tr("S&ettle time:"));
  setLabel(qobject_cast<QFormLayout*>(timingGroup_->layout()), watchdog_, tr("&Watchdog (longest a light stays on):"));
  setLabel(qobject_cast<QFormLayout*>(timingGroup_->layout()), aimDistance_, tr("Lights' aim &distance:"));
  settle_->setSuffix(tr(" ms"));
  watchdog_->setSuffix(tr(" ms"));
  aimDistance_->setSuffix(tr(" m"));
  aimDistance_->setSpecialValueText(tr("unknown"));
  calibrateTiming_->setText(tr("Calibrate &timing"));
  calibrateTiming_->setToolTip(tr("Switch each light several times, find the first frame that shows it (cameras and "
                                    "streams deliver late) and set the settle time from that with a margin"));
  rebuildRelayButtons();
  if (boardsText_.isEmpty()) setText(boardsResult_, &boardsText_, tr("No search for relay boards yet."), false);
}

void CameraLightsTab::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void CameraLightsTab::setStation(StationDocument* document, int camera) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  camera_ = camera;
  if (document_) {
    connect(document_, &StationDocument::cameraChanged, this, [this](int index) {
      if (index == camera_) refresh();
    });
    connect(document_, &StationDocument::reset, this, &CameraLightsTab::refresh);
  }
  refresh();
}

void CameraLightsTab::timingDone() {
  calibrateTiming_->setEnabled(true);
  const TimingTest t = timingWatcher_.result();
  if (!t.error.empty()) {
    timingResult_->setText(tr("Calibrate timing failed: %1").arg(QString::fromStdString(t.error)));
    return;
  }
  const QLocale locale;
  const int settle = static_cast<int>(t.timing.settle.count());
  timingResult_->setText(
      (t.timing.consistent ? tr("Each light shows %1 frame(s) after its switch; settle time set to %2 ms.")
                           : tr("The lights show up to %1 frame(s) after their switch, not always the same; "
                                "settle time set to %2 ms for the slowest."))
          .arg(t.timing.delayFrames)
          .arg(locale.toString(settle)));
  edit(tr("settle time"), -1, [settle](hw::CameraConfig& c) { c.settleMs = settle; });
}

void CameraLightsTab::setUsbFactory(UsbFactory usb) {
  usb_ = std::move(usb);
  hw::RigDevices devices;
  devices.usb = usb_;
  sequence_->setDevices(devices);
}

bool CameraLightsTab::hasCamera() const { return document_ && camera_ >= 0 && camera_ < document_->cameraCount(); }
const hw::CameraConfig& CameraLightsTab::camera() const { return document_->camera(camera_); }

void CameraLightsTab::edit(const QString& what, int mergeKey, const std::function<void(hw::CameraConfig&)>& change) {
  if (!hasCamera()) return;
  hw::CameraConfig c = camera();
  change(c);
  document_->editCamera(camera_, c, what, mergeKey);
}

void CameraLightsTab::sourceKindChosen() {
  const auto kind = static_cast<hw::SourceKind>(sourceKind_->currentData().toInt());
  edit(tr("source"), -1, [kind](hw::CameraConfig& c) {
    c.source.kind = kind;
    // Simulated lights need the simulated camera; a real camera starts without lights.
    if (kind != hw::SourceKind::Sim && c.lights.kind == hw::LightsKind::Sim) c.lights.kind = hw::LightsKind::None;
  });
}

void CameraLightsTab::refresh() {
  const bool open = hasCamera();
  setEnabled(open);
  sequence_->runButton()->setEnabled(open && !sequence_->running());
  if (!open) {
    problems_->setText(tr("No station is open for this camera."));
    return;
  }
  const hw::CameraConfig& c = camera();
  sequence_->setCamera(c);
  const QSignalBlocker b1(sourceKind_), b2(simScene_), b3(simSeed_), b4(usbIndex_), b5(location_), b6(fps_),
      b7(lightsKind_), b8(settle_), b9(watchdog_), b10(aimDistance_);
  sourceKind_->setCurrentIndex(sourceKind_->findData(static_cast<int>(c.source.kind)));
  simScene_->setCurrentIndex(std::max(0, simScene_->findData(QString::fromStdString(c.source.sim.scene))));
  simSeed_->setValue(static_cast<int>(c.source.sim.seed));
  usbIndex_->setValue(c.source.usbIndex);
  location_->setText(QString::fromStdString(c.source.location));
  fps_->setValue(c.source.fps);
  const hw::SourceKind kind = c.source.kind;
  sourceForm_->setRowVisible(simScene_, kind == hw::SourceKind::Sim);
  sourceForm_->setRowVisible(simSeed_, kind == hw::SourceKind::Sim);
  sourceForm_->setRowVisible(usbIndex_, kind == hw::SourceKind::Usb);
  sourceForm_->setRowVisible(location_->parentWidget(), kind == hw::SourceKind::Url || kind == hw::SourceKind::VideoFile ||
                                                            kind == hw::SourceKind::Folder);
  browse_->setVisible(kind == hw::SourceKind::VideoFile || kind == hw::SourceKind::Folder);
  lightsKind_->setCurrentIndex(lightsKind_->findData(static_cast<int>(c.lights.kind)));
  const bool relays = c.lights.kind == hw::LightsKind::Dcttech;
  findBoards_->setEnabled(relays);
  boards_->setEnabled(relays);
  settle_->setValue(c.settleMs);
  watchdog_->setValue(c.watchdogMs);
  aimDistance_->setValue(c.aimDistanceM);
  const int rows = c.lights.kind == hw::LightsKind::None
                       ? 0
                       : static_cast<int>(std::max(c.placements.size(), relays ? c.lights.relays.size() : 0));
  if (table_->rowCount() != rows) rebuildTable(rows);
  for (int r = 0; r < rows; ++r) {
    QSpinBox* relay = relayBox(r);
    const QSignalBlocker block(relay);
    relay->setEnabled(relays);
    relay->setValue(relays && r < static_cast<int>(c.lights.relays.size()) ? c.lights.relays[static_cast<std::size_t>(r)] : 0);
    for (int col = PosX; col <= AimZ; ++col) {
      QDoubleSpinBox* box = coordinate(r, static_cast<Column>(col));
      const QSignalBlocker blockBox(box);
      const bool has = r < static_cast<int>(c.placements.size());
      box->setEnabled(has);
      if (has) {
        const hw::LightPlacement& p = c.placements[static_cast<std::size_t>(r)];
        box->setValue(col <= PosZ ? p.position[col - PosX] : p.aim[col - AimX]);
      }
    }
  }
  addLight_->setEnabled(c.lights.kind != hw::LightsKind::None && rows < 8);
  removeLight_->setEnabled(rows > (c.lights.kind == hw::LightsKind::Sim ? 2 : 1));
  problems_->setText(document_->cameraProblems(camera_).join(u'\n'));
  problems_->setVisible(!problems_->text().isEmpty());
}

void CameraLightsTab::rebuildTable(int rows) {
  table_->setRowCount(rows);
  QStringList names;
  for (int r = 0; r < rows; ++r) {
    names << tr("Light %1").arg(r + 1);
    auto* relay = new QSpinBox(table_);
    relay->setRange(0, 8);
    relay->setSpecialValueText(tr("none"));
    table_->setCellWidget(r, RelayColumn, relay);
    connect(relay, &QSpinBox::valueChanged, this, [this, r](int v) {
      edit(tr("light %1 relay").arg(r + 1), KeyCells + r * 10, [r, v](hw::CameraConfig& c) {
        if (static_cast<int>(c.lights.relays.size()) <= r) c.lights.relays.resize(static_cast<std::size_t>(r) + 1, 0);
        c.lights.relays[static_cast<std::size_t>(r)] = v;
      });
    });
    for (int col = PosX; col <= AimZ; ++col) {
      QDoubleSpinBox* box = metresBox(table_);
      table_->setCellWidget(r, col, box);
      connect(box, &QDoubleSpinBox::valueChanged, this, [this, r, col](double v) {
        const QString what = col <= PosZ ? tr("light %1 position").arg(r + 1) : tr("light %1 aim").arg(r + 1);
        edit(what, KeyCells + r * 10 + col, [r, col, v](hw::CameraConfig& c) {
          if (r >= static_cast<int>(c.placements.size())) return;
          hw::LightPlacement& p = c.placements[static_cast<std::size_t>(r)];
          (col <= PosZ ? p.position[col - PosX] : p.aim[col - AimX]) = v;
        });
      });
    }
  }
  table_->setVerticalHeaderLabels(names);
}

QSpinBox* CameraLightsTab::relayBox(int light) const {
  return qobject_cast<QSpinBox*>(table_->cellWidget(light, RelayColumn));
}

QDoubleSpinBox* CameraLightsTab::coordinate(int light, Column column) const {
  return qobject_cast<QDoubleSpinBox*>(table_->cellWidget(light, column));
}

void CameraLightsTab::addLight() {
  edit(tr("add light"), -1, [](hw::CameraConfig& c) {
    hw::LightPlacement p;
    if (!c.placements.empty()) p = c.placements.back();
    p.position.x() = -p.position.x();  // the next one on the other side
    c.placements.push_back(p);
    if (c.lights.kind == hw::LightsKind::Dcttech) {
      int next = 1;
      while (std::find(c.lights.relays.begin(), c.lights.relays.end(), next) != c.lights.relays.end()) ++next;
      c.lights.relays.resize(c.placements.size() - 1);
      c.lights.relays.push_back(next);
    }
  });
}

void CameraLightsTab::removeLight() {
  edit(tr("remove light"), -1, [](hw::CameraConfig& c) {
    if (!c.placements.empty()) c.placements.pop_back();
    if (c.lights.relays.size() > c.placements.size()) c.lights.relays.resize(c.placements.size());
  });
}

void CameraLightsTab::testSource() {
  if (!hasCamera() || testingSource()) return;
  testSource_->setEnabled(false);
  setText(sourceResult_, &sourceText_, tr("Opening %1…").arg(QString::fromStdString(camera().source.describe())), false);
  const hw::CameraConfig c = camera();
  sourceWatcher_.setFuture(QtConcurrent::run([c] { return gui::testSource(c, std::chrono::milliseconds(2000)); }));
}

void CameraLightsTab::sourceDone() {
  testSource_->setEnabled(true);
  const SourceTest r = sourceWatcher_.result();
  if (!r.error.empty()) {
    preview_->clear();
    preview_->hide();
    setText(sourceResult_, &sourceText_, tr("The camera does not answer: %1").arg(QString::fromStdString(r.error)), true);
  } else {
    preview_->setImage(widgets::toQImage(r.lastFrame));
    preview_->show();
    setText(sourceResult_, &sourceText_,
            tr("%1 frames in %2 s, %3 fps, %4×%5, %6 outage(s).")
                .arg(r.probe.frames)
                .arg(QLocale().toString(r.probe.seconds, 'f', 1), QLocale().toString(r.probe.fps, 'f', 1))
                .arg(r.probe.width)
                .arg(r.probe.height)
                .arg(r.probe.outages.size()),
            false);
  }
  emit sourceTested();
}

void CameraLightsTab::findBoards() {
  if (boardsWatcher_.isRunning()) return;
  findBoards_->setEnabled(false);
  setText(boardsResult_, &boardsText_, tr("Looking for relay boards…"), false);
  const UsbFactory usb = usb_;
  boardsWatcher_.setFuture(QtConcurrent::run([usb] { return scanRelayBoards(usb); }));
}

void CameraLightsTab::boardsDone() {
  findBoards_->setEnabled(hasCamera() && camera().lights.kind == hw::LightsKind::Dcttech);
  const RelayScan r = boardsWatcher_.result();
  found_ = r.boards;
  boards_->clear();
  for (const hw::RelayBoardSummary& b : found_)
    boards_->addItem(tr("%1 (%n relay(s), at %2)", nullptr, b.relays)
                         .arg(QString::fromStdString(b.serial), QString::fromStdString(b.location)),
                     QString::fromStdString(b.serial));
  if (hasCamera()) {
    const int configured = boards_->findData(QString::fromStdString(camera().lights.serial));
    if (configured >= 0) boards_->setCurrentIndex(configured);
  }
  QString text = !r.error.empty() ? tr("No relay board can be searched for: %1").arg(QString::fromStdString(r.error))
                                  : tr("%n relay board(s) found.", nullptr, static_cast<int>(found_.size()));
  for (const std::string& p : r.problems) text += u' ' + QString::fromStdString(p);
  setText(boardsResult_, &boardsText_, text, !r.error.empty() || found_.empty() || !r.problems.empty());
  rebuildRelayButtons();
  emit boardsFound();
}

void CameraLightsTab::rebuildRelayButtons() {
  for (QPushButton* b : relayButtons_) delete b;
  relayButtons_.clear();
  const int index = boards_->currentIndex();
  if (index < 0 || index >= static_cast<int>(found_.size())) return;
  for (int k = 1; k <= found_[static_cast<std::size_t>(index)].relays; ++k) {
    auto* button = new QPushButton(tr("Test relay %1").arg(k), lightsGroup_);
    button->setToolTip(tr("Switch relay %1 on for a second, then off").arg(k));
    relayGrid_->addWidget(button, (k - 1) / 4, (k - 1) % 4);
    connect(button, &QPushButton::clicked, this, [this, k] { testRelay(k); });
    relayButtons_.append(button);
  }
}

void CameraLightsTab::testRelay(int relay) {
  const int index = boards_->currentIndex();
  if (relayWatcher_.isRunning() || index < 0 || index >= static_cast<int>(found_.size())) return;
  for (QPushButton* b : relayButtons_) b->setEnabled(false);
  const std::string serial = found_[static_cast<std::size_t>(index)].serial;
  setText(relayResult_, &relayText_, tr("Relay %1 of %2 switched on and off.").arg(relay).arg(QString::fromStdString(serial)), false);
  const UsbFactory usb = usb_;
  relayWatcher_.setFuture(QtConcurrent::run([usb, serial, relay] {
    return QString::fromStdString(pulseRelay(usb, serial, relay, std::chrono::milliseconds(1000)));
  }));
}

void CameraLightsTab::setText(QLabel* label, QString* store, const QString& text, bool error) {
  *store = text;
  label->setText(text);
  label->setStyleSheet(error ? QStringLiteral("color: #ff6b6b;") : QString());
}

}  // namespace vigil::gui
