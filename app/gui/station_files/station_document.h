#pragma once
// The station configuration open for commissioning: the loaded hw::StationConfig and its
// file. Every edit of a camera is a command on an undo stack (undo and redo until the
// station is saved); save() writes the file all-or-nothing and then puts every changed
// field, old -> new in words, into the audit trail through the sink the workstation gives
// (IncidentStore::recordStationChange with the technician's Actor). A save that fails (a
// read-only folder, a full disk, a configuration that would not load back) says why and
// loses nothing: the edits stay, undoable, and the file is untouched.

#include "vigil/hw/station/station_changes.h"
#include "vigil/hw/station/station_config.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>

#include <functional>
#include <string>
#include <vector>

namespace vigil::gui {

class StationDocument : public QObject {
  Q_OBJECT

 public:
  // One changed field for the audit trail; throws (a store error) when it cannot record it.
  using AuditSink = std::function<void(const std::string& what, const std::string& before, const std::string& after)>;

  explicit StationDocument(QObject* parent = nullptr);

  // Loads `path`; false with the loader's message in lastError() (nothing changes then).
  bool open(const QString& path);
  // A configuration not read from a file (the built-in simulated station): save() writes
  // it to `path`; empty: saveAs() is needed.
  void setConfig(hw::StationConfig config, const QString& path = QString());

  const hw::StationConfig& config() const { return config_; }
  // The configuration as the file holds it (without the unsaved edits).
  const hw::StationConfig& savedConfig() const { return saved_; }
  QString path() const { return path_; }
  int cameraCount() const { return static_cast<int>(config_.cameras.size()); }
  // Camera `index` (0-based); throws std::out_of_range for another.
  const hw::CameraConfig& camera(int index) const;
  // The problems of camera `index` (a relay given twice, a light without a position), in
  // the configuration's words.
  QStringList cameraProblems(int index) const;

  // Replaces camera `index` by `after` as one undoable edit called `description` ("light 2
  // position"). Consecutive edits with the same non-negative `mergeKey` of one camera merge
  // into one step (a spin box being turned). Nothing happens when `after` changes nothing;
  // false for an index out of range.
  bool editCamera(int index, const hw::CameraConfig& after, const QString& description, int mergeKey = -1);

  QUndoStack* undoStack() { return &undo_; }
  bool isModified() const;
  // What save() would put in the audit trail.
  std::vector<hw::StationChange> changesSinceSave() const { return hw::stationChanges(saved_, config_); }

  void setAuditSink(AuditSink sink) { audit_ = std::move(sink); }

  // Writes the file, then records the changes. False with the reason in lastError() when
  // the file could not be written (nothing is lost) or when the audit trail refused a change
  // (the file is written; the unrecorded changes are recorded with the next save).
  bool save();
  bool saveAs(const QString& path);
  // Records at once, in the file and the audit trail, that camera `index` keeps its zones in
  // `zonesFile` (relative to the station file's folder): the commissioning's first save of
  // its zones. Only that field is written; other unsaved edits stay unsaved and undoable, and
  // undoing them never takes the zones file back. False with the reason in lastError() when
  // the file could not be written: the change then waits, undoable, for the next save.
  bool recordZonesFile(int index, const std::string& zonesFile);
  QString lastError() const { return error_; }
  // Changes written to the file but not yet in the audit trail.
  const std::vector<hw::StationChange>& unrecorded() const { return unrecorded_; }

 signals:
  void cameraChanged(int index);
  // The whole configuration was replaced (open, setConfig).
  void reset();
  void saved();
  void saveFailed(const QString& message);
  // recordZonesFile wrote the file.
  void zonesFileRecorded(int index);

 private:
  friend class EditCameraCommand;
  void applyCamera(int index, const hw::CameraConfig& camera);
  bool recordUnrecorded();
  // Checks that `config` would load back, writes it to path_; false with error_ set.
  bool writeFile(hw::StationConfig& config);

  hw::StationConfig config_, saved_;
  QString path_, error_;
  QUndoStack undo_;
  AuditSink audit_;
  std::vector<hw::StationChange> unrecorded_;
};

}  // namespace vigil::gui
