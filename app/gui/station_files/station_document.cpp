#include "station_document.h"

#include "vigil/core/error.h"

#include <QUndoCommand>

#include <stdexcept>

namespace vigil::gui {

namespace {

// Exactly, as the file would hold them (the audit's words round numbers to 6 digits).
std::string cameraJson(const hw::CameraConfig& c) {
  hw::StationConfig one;
  one.cameras.push_back(c);
  return hw::stationConfigJson(one);
}
bool sameCamera(const hw::CameraConfig& a, const hw::CameraConfig& b) { return cameraJson(a) == cameraJson(b); }

}  // namespace

class EditCameraCommand : public QUndoCommand {
 public:
  EditCameraCommand(StationDocument* doc, int index, hw::CameraConfig before, hw::CameraConfig after,
                    const QString& text, int mergeKey)
      : QUndoCommand(text), doc_(doc), index_(index), mergeKey_(mergeKey), before_(std::move(before)),
        after_(std::move(after)) {}

  void undo() override { doc_->applyCamera(index_, before_); }
  // The zones file was recorded meanwhile: neither side of this edit may take it back.
  void keepZonesFile(int index, const std::string& zonesFile) {
    if (index != index_) return;
    before_.zonesFile = after_.zonesFile = zonesFile;
  }
  void redo() override { doc_->applyCamera(index_, after_); }
  // Qt merges commands of one id; the id says which field, the index which camera.
  int id() const override { return mergeKey_ < 0 ? -1 : mergeKey_; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = dynamic_cast<const EditCameraCommand*>(other);
    if (!next || next->index_ != index_) return false;
    after_ = next->after_;
    setObsolete(sameCamera(before_, after_));  // turned back to where it started
    return true;
  }

 private:
  StationDocument* doc_;
  int index_, mergeKey_;
  hw::CameraConfig before_, after_;
};

StationDocument::StationDocument(QObject* parent) : QObject(parent) {}

bool StationDocument::open(const QString& path) {
  try {
    hw::StationConfig loaded = hw::loadStationConfig(path.toStdString());
    setConfig(std::move(loaded), path);
    return true;
  } catch (const std::exception& e) {
    error_ = QString::fromStdString(e.what());
    return false;
  }
}

void StationDocument::setConfig(hw::StationConfig config, const QString& path) {
  config_ = std::move(config);
  config_.path = path.toStdString();
  saved_ = config_;
  path_ = path;
  error_.clear();
  unrecorded_.clear();
  undo_.clear();
  emit reset();
}

bool StationDocument::isModified() const {
  return hw::stationConfigJson(saved_) != hw::stationConfigJson(config_);
}

const hw::CameraConfig& StationDocument::camera(int index) const {
  if (index < 0 || index >= cameraCount()) throw std::out_of_range("no camera " + std::to_string(index));
  return config_.cameras[static_cast<std::size_t>(index)];
}

QStringList StationDocument::cameraProblems(int index) const {
  QStringList out;
  if (index < 0 || index >= cameraCount()) return out;
  for (const std::string& p : config_.cameraProblems(static_cast<std::size_t>(index))) out << QString::fromStdString(p);
  return out;
}

bool StationDocument::editCamera(int index, const hw::CameraConfig& after, const QString& description, int mergeKey) {
  if (index < 0 || index >= cameraCount()) return false;
  const hw::CameraConfig& before = camera(index);
  if (sameCamera(before, after)) return true;
  undo_.push(new EditCameraCommand(this, index, before, after, description, mergeKey));
  return true;
}

void StationDocument::applyCamera(int index, const hw::CameraConfig& camera) {
  config_.cameras[static_cast<std::size_t>(index)] = camera;
  emit cameraChanged(index);
}

bool StationDocument::saveAs(const QString& path) {
  const QString old = path_;
  path_ = path;
  if (save()) return true;
  if (unrecorded_.empty()) path_ = old;  // nothing written: still the old file
  return false;
}

bool StationDocument::save() {
  error_.clear();
  if (path_.isEmpty()) {
    error_ = tr("The station was not saved: it has no file yet (use Save as)");
    emit saveFailed(error_);
    return false;
  }
  const std::vector<hw::StationChange> changes = changesSinceSave();
  hw::StationConfig toWrite = config_;
  if (!writeFile(toWrite)) {
    emit saveFailed(error_);
    return false;
  }
  config_.path = toWrite.path;
  saved_ = config_;
  undo_.clear();  // undo lasts until the save
  unrecorded_.insert(unrecorded_.end(), changes.begin(), changes.end());
  if (!recordUnrecorded()) {
    emit saveFailed(error_);
    emit saved();
    return false;
  }
  emit saved();
  return true;
}

bool StationDocument::writeFile(hw::StationConfig& toWrite) {
  toWrite.path = path_.toStdString();
  try {
    // A file the workstation would refuse to load is never written.
    hw::parseStationConfig(hw::stationConfigJson(toWrite), toWrite.path);
    hw::saveStationConfig(toWrite, toWrite.path);
  } catch (const std::exception& e) {
    error_ = tr("The station was not saved: %1. Your changes are kept.").arg(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool StationDocument::recordZonesFile(int index, const std::string& zonesFile) {
  error_.clear();
  if (index < 0 || index >= cameraCount() || index >= static_cast<int>(saved_.cameras.size())) return false;
  const auto k = static_cast<std::size_t>(index);
  if (saved_.cameras[k].zonesFile == zonesFile && config_.cameras[k].zonesFile == zonesFile) return true;
  hw::StationConfig next = saved_;
  next.cameras[k].zonesFile = zonesFile;
  if (path_.isEmpty() || !writeFile(next)) {
    if (path_.isEmpty()) error_ = tr("The station was not saved: it has no file yet (use Save as)");
    // Kept as an ordinary edit: the next save of the station records it.
    hw::CameraConfig edited = config_.cameras[k];
    edited.zonesFile = zonesFile;
    editCamera(index, edited, tr("zones file"));
    emit saveFailed(error_);
    return false;
  }
  const std::vector<hw::StationChange> changes = hw::stationChanges(saved_, next);
  saved_ = next;
  config_.path = next.path;
  config_.cameras[k].zonesFile = zonesFile;
  // The edits still on the undo stack hold whole cameras: each keeps the recorded file.
  for (int i = 0; i < undo_.count(); ++i)
    if (auto* edit = dynamic_cast<EditCameraCommand*>(const_cast<QUndoCommand*>(undo_.command(i))))
      edit->keepZonesFile(index, zonesFile);
  unrecorded_.insert(unrecorded_.end(), changes.begin(), changes.end());
  emit cameraChanged(index);
  emit zonesFileRecorded(index);
  if (!recordUnrecorded()) {
    emit saveFailed(error_);
    return false;
  }
  return true;
}

bool StationDocument::recordUnrecorded() {
  if (!audit_) {
    unrecorded_.clear();  // no audit trail wired (tests, the CLI's own files)
    return true;
  }
  while (!unrecorded_.empty()) {
    const hw::StationChange& c = unrecorded_.front();
    try {
      audit_(c.what, c.before, c.after);
    } catch (const std::exception& e) {
      error_ = tr("The station was saved, but %n change(s) are not in the audit trail yet (%1); they are recorded "
                  "with the next save.",
                  nullptr, static_cast<int>(unrecorded_.size()))
                   .arg(QString::fromStdString(e.what()));
      return false;
    }
    unrecorded_.erase(unrecorded_.begin());
  }
  return true;
}

}  // namespace vigil::gui
