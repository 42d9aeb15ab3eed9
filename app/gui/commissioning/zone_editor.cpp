#include "zone_editor.h"
#include "vigil/widgets/common/headline_label.h"

#include "still_picture.h"
#include "zones_file.h"
#include "vigil/core/error.h"
#include "vigil/segment/cluster_count.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/overlays/cluster_overlay.h"
#include "vigil/widgets/common/image_conversion.h"
#include "vigil/widgets/commissioning/polygon_tool.h"
#include "vigil/widgets/overlays/zone_overlay.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QEvent>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace vigil::gui {

// One undoable change: the whole zone set before and after (zone sets are small).
class ZonesCommand : public QUndoCommand {
 public:
  ZonesCommand(ZoneEditor* editor, zones::CameraZones before, zones::CameraZones after, const QString& text)
      : QUndoCommand(text), editor_(editor), before_(std::move(before)), after_(std::move(after)) {}
  void redo() override { editor_->apply(after_); }
  void undo() override { editor_->apply(before_); }

 private:
  ZoneEditor* editor_;
  zones::CameraZones before_, after_;
};

namespace {

std::string jsonOrEmpty(const zones::CameraZones& z) {
  try {
    return zones::zonesToJson(z);
  } catch (const InputError&) {
    return {};
  }
}

bool sameZones(const zones::CameraZones& a, const zones::CameraZones& b) {
  return a.camera == b.camera && a.imageSize == b.imageSize && jsonOrEmpty(a) == jsonOrEmpty(b);
}

QPolygonF toQPolygon(const std::vector<cv::Point2d>& p) {
  QPolygonF out;
  for (const cv::Point2d& v : p) out << QPointF(v.x, v.y);
  return out;
}

std::vector<cv::Point2d> toPoints(const QPolygonF& p) {
  std::vector<cv::Point2d> out;
  for (const QPointF& v : p) out.emplace_back(v.x(), v.y());
  return out;
}

}  // namespace

ZoneEditor::ZoneEditor(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("zoneEditor"));
  view_ = new widgets::CameraView(this);
  polygonTool_ = new widgets::PolygonTool(this);
  zoneOverlay_ = new widgets::ZoneOverlay(this);
  clusterOverlay_ = new widgets::ClusterOverlay(this);
  view_->addOverlay(clusterOverlay_);
  view_->addOverlay(zoneOverlay_);
  undo_ = new QUndoStack(this);

  title_ = new widgets::HeadlineLabel(1.3, this);
  title_->setObjectName(QStringLiteral("zoneEditorTitle"));
  help_ = new QLabel(this);
  help_->setWordWrap(true);
  pictureButton_ = new QPushButton(this);
  outlineButton_ = new QPushButton(this);
  clusterButton_ = new QPushButton(this);
  clusterZoneButton_ = new QPushButton(this);
  removeButton_ = new QPushButton(this);
  saveButton_ = new QPushButton(this);
  revertButton_ = new QPushButton(this);
  zoneList_ = new QListWidget(this);
  zoneList_->setObjectName(QStringLiteral("zoneList"));
  zoneList_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  clusterList_ = new QListWidget(this);
  clusterList_->setObjectName(QStringLiteral("clusterList"));
  statusLabel_ = new QLabel(this);
  statusLabel_->setWordWrap(true);

  auto* side = new QVBoxLayout;
  side->addWidget(title_);
  side->addWidget(help_);
  side->addWidget(pictureButton_);
  side->addWidget(outlineButton_);
  side->addWidget(clusterButton_);
  zonesHeading_ = new QLabel(this);
  clustersHeading_ = new QLabel(this);
  side->addWidget(zonesHeading_);
  side->addWidget(zoneList_, 2);
  side->addWidget(removeButton_);
  side->addWidget(clustersHeading_);
  side->addWidget(clusterList_, 1);
  side->addWidget(clusterZoneButton_);
  side->addWidget(statusLabel_);
  auto* saveRow = new QHBoxLayout;
  saveRow->addWidget(saveButton_);
  saveRow->addWidget(revertButton_);
  side->addLayout(saveRow);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(view_, 3);
  layout->addLayout(side, 1);

  undoAction_ = undo_->createUndoAction(this);
  undoAction_->setShortcut(QKeySequence::Undo);
  redoAction_ = undo_->createRedoAction(this);
  redoAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
  saveAction_ = new QAction(this);
  saveAction_->setShortcut(QKeySequence::Save);
  deleteAction_ = new QAction(this);
  deleteAction_->setShortcut(QKeySequence::Delete);
  deleteAction_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  for (QAction* a : {undoAction_, redoAction_, saveAction_, deleteAction_}) {
    if (a != deleteAction_) a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(a);
  }

  connect(pictureButton_, &QPushButton::clicked, this, &ZoneEditor::takePicture);
  connect(outlineButton_, &QPushButton::clicked, this, &ZoneEditor::startOutline);
  connect(clusterButton_, &QPushButton::clicked, this, &ZoneEditor::clusterColours);
  connect(clusterZoneButton_, &QPushButton::clicked, this, &ZoneEditor::addClusterZone);
  connect(removeButton_, &QPushButton::clicked, this, &ZoneEditor::removeSelectedZone);
  connect(deleteAction_, &QAction::triggered, this, &ZoneEditor::removeSelectedZone);
  connect(saveButton_, &QPushButton::clicked, this, &ZoneEditor::save);
  connect(saveAction_, &QAction::triggered, this, &ZoneEditor::save);
  connect(revertButton_, &QPushButton::clicked, this, &ZoneEditor::revert);
  connect(polygonTool_, &widgets::PolygonTool::polygonFinished, this, &ZoneEditor::addOutline);
  connect(polygonTool_, &widgets::CameraTool::messageEmitted, this, [this](const QString& m) { showStatus(m); });
  connect(zoneList_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    const int row = zoneList_->row(item);
    if (row >= 0 && row < static_cast<int>(zones_.zones.size()) &&
        item->text().toStdString() != zones_.zones[static_cast<size_t>(row)].name)
      renameSelectedZone(item->text());
  });
  connect(zoneList_, &QListWidget::currentRowChanged, this, [this] { refresh(); });
  connect(clusterList_, &QListWidget::currentRowChanged, this, [this] { refresh(); });
  connect(&watcher_, &QFutureWatcher<segment::FcmResult>::finished, this, &ZoneEditor::clustered);
  connect(undo_, &QUndoStack::cleanChanged, this, [this] { refresh(); });
  retranslate();
  refresh();
}

ZoneEditor::~ZoneEditor() {
  watcher_.waitForFinished();
  // The undo stack, a child, announces its end (cleanChanged) after these members are gone.
  disconnect(undo_, nullptr, this, nullptr);
}

void ZoneEditor::retranslate() {
  help_->setText(tr("Take a still picture of the empty scene, then outline each danger zone (click its "
                    "corners) or cluster the colours and make a zone of the platform band's cluster. "
                    "Zones are used by the live alarms once saved."));
  pictureButton_->setText(tr("Take &picture"));
  pictureButton_->setToolTip(tr("Use the current live frame as the still picture (choose a moment when the zone is empty)"));
  outlineButton_->setText(tr("&Outline a zone"));
  outlineButton_->setToolTip(tr("Click the zone's corners on the picture; Enter closes it, Backspace removes a corner, Esc abandons"));
  clusterButton_->setText(tr("&Cluster colours"));
  clusterButton_->setToolTip(tr("Fuzzy C-means on the picture's colours with the number of clusters chosen automatically"));
  clusterZoneButton_->setText(tr("Zone from &selected cluster"));
  clusterZoneButton_->setToolTip(tr("A zone of the pixels in the selected colour cluster, inside the selected outline if one is selected"));
  removeButton_->setText(tr("&Remove zone"));
  zonesHeading_->setText(tr("Zones (double-click a name to rename it)"));
  clustersHeading_->setText(tr("Colour clusters of the picture"));
  saveButton_->setText(tr("Save zones"));
  saveButton_->setToolTip(tr("Write the zones file of this camera (Ctrl+S)"));
  revertButton_->setText(tr("Revert"));
  undoAction_->setText(tr("Undo zone change"));
  redoAction_->setText(tr("Redo zone change"));
  saveAction_->setText(tr("Save zones"));
  deleteAction_->setText(tr("Remove zone"));
  refresh();
}

void ZoneEditor::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void ZoneEditor::setCamera(const QString& camera, const QString& file, const QString& saveFile) {
  camera_ = camera;
  file_ = file.isEmpty() ? zonesFilePath(camera) : file;
  saveFile_ = saveFile.isEmpty() ? file_ : saveFile;
  keptAside_.clear();
  undo_->clear();
  zones::CameraZones loaded;
  loaded.camera = camera.toStdString();
  if (QFileInfo::exists(file_)) {
    try {
      loaded = zones::loadZones(QDir::toNativeSeparators(file_).toStdString());
      showStatus(tr("%n zone(s) loaded from %1", nullptr, static_cast<int>(loaded.zones.size()))
                     .arg(QFileInfo(file_).fileName()));
    } catch (const std::exception& e) {
      loaded = zones::CameraZones();
      loaded.camera = camera.toStdString();
      showStatus(tr("The zones file cannot be used (%1); starting with no zones").arg(QString::fromStdString(e.what())), true);
    }
  } else if (saveFile_ != file_ || file.isEmpty()) {
    showStatus(tr("No zones yet for this camera"));
  } else {
    showStatus(tr("The zones file %1 does not exist yet: saving creates it").arg(QDir::toNativeSeparators(file_)));
  }
  zones_ = savedZones_ = loaded;
  refresh();
}

bool ZoneEditor::modified() const { return !sameZones(zones_, savedZones_); }

bool ZoneEditor::change(const zones::CameraZones& next, const QString& text) {
  try {
    next.check();
  } catch (const InputError& e) {
    showStatus(tr("Not applied: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  undo_->push(new ZonesCommand(this, zones_, next, text));
  showStatus(text);
  return true;
}

void ZoneEditor::apply(const zones::CameraZones& zones) {
  zones_ = zones;
  refresh();
}

void ZoneEditor::showLiveFrame(const QImage& frame) {
  latestFrame_ = frame;
  // Only a shown tab repaints the live picture; the hidden one keeps the frame for "Take picture".
  if (!hasPicture() && isVisible()) view_->setImage(frame);
  pictureButton_->setEnabled(!latestFrame_.isNull());
}

void ZoneEditor::takePicture() {
  if (latestFrame_.isNull()) {
    showStatus(tr("No live frame yet"), true);
    return;
  }
  setPicture(bgrCopy(latestFrame_));
}

void ZoneEditor::setPicture(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    showStatus(tr("The picture must be an 8-bit colour image"), true);
    return;
  }
  picture_ = bgr.clone();
  clusters_ = segment::FcmResult();
  clusterOverlay_->clear();
  view_->setImage(widgets::toQImage(picture_));
  const cv::Size size = picture_.size();
  if (zones_.imageSize != size) {
    if (zones_.zones.empty()) {
      zones_.imageSize = size;
      savedZones_.imageSize = savedZones_.zones.empty() ? size : savedZones_.imageSize;
    } else {
      try {
        change(zones_.scaledTo(size), tr("Zones scaled to the picture's size"));
      } catch (const InputError& e) {
        showStatus(tr("The zones were drawn on a picture of another shape (%1); remove them or use that camera's size")
                       .arg(QString::fromStdString(e.what())), true);
      }
    }
  }
  showStatus(tr("Still picture taken (%1 × %2)").arg(size.width).arg(size.height));
  refresh();
}

void ZoneEditor::startOutline() {
  if (!hasPicture()) takePicture();
  if (!hasPicture()) return;
  view_->setTool(polygonTool_);
  view_->setFocus();
  showStatus(tr("Click the zone's first corner on the picture"));
}

QString ZoneEditor::uniqueName(const QString& base) const {
  for (int n = 1;; ++n) {
    const QString name = n == 1 ? base : QStringLiteral("%1 %2").arg(base).arg(n);
    bool taken = false;
    for (const zones::Zone& z : zones_.zones) taken = taken || QString::fromStdString(z.name) == name;
    if (!taken) return name;
  }
}

void ZoneEditor::addOutline(const QPolygonF& polygon) {
  view_->setTool(nullptr);
  zones::CameraZones next = zones_;
  zones::Zone z;
  z.name = uniqueName(tr("zone")).toStdString();
  z.kind = zones::ZoneKind::Polygon;
  z.polygon = toPoints(polygon);
  next.zones.push_back(z);
  if (change(next, tr("Zone \"%1\" outlined").arg(QString::fromStdString(z.name))))
    zoneList_->setCurrentRow(static_cast<int>(zones_.zones.size()) - 1);
}

void ZoneEditor::clusterColours() {
  if (!hasPicture()) takePicture();
  if (!hasPicture() || clustering()) return;
  showStatus(tr("Clustering the picture's colours…"));
  const cv::Mat picture = picture_;
  watcher_.setFuture(QtConcurrent::run([picture] {
    segment::AutoClusterOptions options;
    options.fcm.seed = 1;
    return segment::fuzzyCMeansAuto(picture, options).fcm;
  }));
  refresh();
}

void ZoneEditor::clustered() {
  try {
    clusters_ = watcher_.result();
  } catch (const std::exception& e) {
    clusters_ = segment::FcmResult();
    showStatus(tr("Clustering failed: %1").arg(QString::fromStdString(e.what())), true);
    refresh();
    emit clustersReady();
    return;
  }
  clusterOverlay_->setResult(clusters_);
  clusterList_->clear();
  for (size_t i = 0; i < clusters_.centres.size(); ++i) {
    const cv::Vec3d& c = clusters_.centres[i];
    QPixmap swatch(16, 16);
    swatch.fill(QColor(static_cast<int>(c[2]), static_cast<int>(c[1]), static_cast<int>(c[0])));
    auto* item = new QListWidgetItem(QIcon(swatch),
                                     tr("Cluster %1: %2 % of the picture (R %3, G %4, B %5)")
                                         .arg(i + 1)
                                         .arg(QLocale().toString(100.0 * clusters_.share[i], 'f', 1))
                                         .arg(qRound(c[2]))
                                         .arg(qRound(c[1]))
                                         .arg(qRound(c[0])),
                                     clusterList_);
    item->setForeground(widgets::ClusterOverlay::colourFor(static_cast<int>(i)));
  }
  showStatus(tr("%n colour cluster(s) found; select the band's and press \"Zone from selected cluster\"", nullptr,
                static_cast<int>(clusters_.centres.size())));
  refresh();
  emit clustersReady();
}

int ZoneEditor::selectedZone() const {
  const int row = zoneList_->currentRow();
  return row >= 0 && row < static_cast<int>(zones_.zones.size()) ? row : -1;
}

void ZoneEditor::addClusterZone() {
  const int cluster = clusterList_->currentRow();
  if (cluster < 0 || cluster >= static_cast<int>(clusters_.centres.size())) {
    showStatus(tr("Select a colour cluster first"), true);
    return;
  }
  zones::CameraZones next = zones_;
  zones::Zone z;
  z.kind = zones::ZoneKind::ColourCluster;
  z.centres = clusters_.centres;
  z.cluster = cluster;
  const int outline = selectedZone();
  if (outline >= 0 && zones_.zones[static_cast<size_t>(outline)].kind == zones::ZoneKind::Polygon)
    z.polygon = zones_.zones[static_cast<size_t>(outline)].polygon;
  z.name = uniqueName(tr("colour zone")).toStdString();
  next.zones.push_back(z);
  if (change(next, tr("Zone \"%1\" from colour cluster %2").arg(QString::fromStdString(z.name)).arg(cluster + 1)))
    zoneList_->setCurrentRow(static_cast<int>(zones_.zones.size()) - 1);
}

void ZoneEditor::removeSelectedZone() {
  const int row = selectedZone();
  if (row < 0) return;
  zones::CameraZones next = zones_;
  const QString name = QString::fromStdString(next.zones[static_cast<size_t>(row)].name);
  next.zones.erase(next.zones.begin() + row);
  change(next, tr("Zone \"%1\" removed").arg(name));
}

void ZoneEditor::renameSelectedZone(const QString& name) {
  const int row = selectedZone();
  if (row < 0) return;
  zones::CameraZones next = zones_;
  const QString before = QString::fromStdString(next.zones[static_cast<size_t>(row)].name);
  next.zones[static_cast<size_t>(row)].name = name.trimmed().toStdString();
  if (!change(next, tr("Zone \"%1\" renamed \"%2\"").arg(before, name.trimmed()))) refresh();
}

bool ZoneEditor::save() {
  if (camera_.isEmpty()) {
    showStatus(tr("No camera to save zones for"), true);
    return false;
  }
  zones::CameraZones out = zones_;
  out.camera = camera_.toStdString();
  if (out.imageSize.width <= 0) {
    showStatus(tr("Take a picture first: zones are drawn on the camera's picture size"), true);
    return false;
  }
  QString keptAs;
  try {
    QDir().mkpath(QFileInfo(saveFile_).absolutePath());
    if (!setAsideIfNeeded(&keptAs)) return false;
    zones::saveZones(out, QDir::toNativeSeparators(saveFile_).toStdString());
  } catch (const std::exception& e) {
    showStatus(tr("Not saved: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  file_ = saveFile_;
  keptAside_ = keptAs;
  savedZones_ = zones_ = out;
  undo_->setClean();
  QString text = tr("%n zone(s) saved to %1", nullptr, static_cast<int>(out.zones.size())).arg(QFileInfo(file_).fileName());
  if (!keptAs.isEmpty())
    text += u' ' + tr("The file that was there is kept as %1.").arg(QDir::toNativeSeparators(keptAs));
  showStatus(text);
  refresh();
  emit saved(file_);
  return true;
}

bool ZoneEditor::setAsideIfNeeded(QString* keptAs) {
  if (!QFileInfo::exists(saveFile_)) return true;
  if (saveFile_ == file_) {
    try {
      zones::loadZones(QDir::toNativeSeparators(saveFile_).toStdString());
      return true;  // the zones this editor loaded, saved over as usual
    } catch (const std::exception&) {
      // Not a zones file (any more): kept below.
    }
  }
  const QString stamp = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  QString aside = saveFile_ + QStringLiteral(".kept-") + stamp;
  for (int n = 2; QFileInfo::exists(aside); ++n) aside = saveFile_ + QStringLiteral(".kept-%1-%2").arg(stamp).arg(n);
  if (!QFile::rename(saveFile_, aside)) {
    showStatus(tr("Not saved: the file %1 is in the way and cannot be set aside").arg(QDir::toNativeSeparators(saveFile_)),
               true);
    return false;
  }
  *keptAs = aside;
  return true;
}

void ZoneEditor::revert() {
  if (!modified()) return;
  change(savedZones_, tr("Zones reverted to the saved file"));
}

void ZoneEditor::showStatus(const QString& text, bool error) {
  status_ = text;
  statusIsError_ = error;
  statusLabel_->setText(text);
  statusLabel_->setStyleSheet(error ? QStringLiteral("color: #ff6b6b;") : QString());
}

QString ZoneEditor::statusText() const { return status_; }

void ZoneEditor::refresh() {
  const QSignalBlocker block(zoneList_);
  const int current = zoneList_->currentRow();
  zoneList_->clear();
  widgets::ZoneDrawing drawing;
  drawing.frameSize = QSize(zones_.imageSize.width, zones_.imageSize.height);
  for (const zones::Zone& z : zones_.zones) {
    const QString name = QString::fromStdString(z.name);
    auto* item = new QListWidgetItem(name, zoneList_);
    item->setFlags(item->flags() | Qt::ItemIsEditable);
    item->setToolTip(z.kind == zones::ZoneKind::Polygon
                         ? tr("Outlined zone, %n corner(s)", nullptr, static_cast<int>(z.polygon.size()))
                         : tr("Colour cluster %1%2").arg(z.cluster + 1).arg(z.polygon.empty() ? tr(", whole picture") : tr(", inside an outline")));
    drawing.polygons << toQPolygon(z.polygon);
    drawing.names << name;
    drawing.occupied << false;
  }
  if (current >= 0 && current < zoneList_->count()) zoneList_->setCurrentRow(current);
  if (drawing.polygons.isEmpty()) zoneOverlay_->clear();
  else zoneOverlay_->setDrawing(drawing);
  const QString who = camera_.isEmpty() ? tr("no camera") : camera_;
  title_->setText(modified() ? tr("Danger zones — %1 (not saved)").arg(who) : tr("Danger zones — %1").arg(who));
  const bool busy = clustering();
  outlineButton_->setEnabled(!busy && (hasPicture() || !latestFrame_.isNull()));
  clusterButton_->setEnabled(!busy && (hasPicture() || !latestFrame_.isNull()));
  clusterZoneButton_->setEnabled(!busy && clusterList_->currentRow() >= 0);
  removeButton_->setEnabled(selectedZone() >= 0);
  saveButton_->setEnabled(modified() && !camera_.isEmpty());
  revertButton_->setEnabled(modified());
}

}  // namespace vigil::gui
