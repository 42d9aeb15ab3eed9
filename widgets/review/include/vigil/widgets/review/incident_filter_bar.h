#pragma once
// The filters of the supervisor's incident browser: a date range, camera, verdict, review
// state and tag. It only collects what the supervisor chose; the app runs the query.

#include <QStringList>
#include <QTimer>
#include <QWidget>

#include "vigil/incidents/incident.h"

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLineEdit;

namespace vigil::widgets {

class IncidentFilterBar : public QWidget {
  Q_OBJECT

 public:
  explicit IncidentFilterBar(QWidget* parent = nullptr);

  // The chosen filters (no paging, no order). Dates are whole UTC days, "to" inclusive.
  incidents::IncidentFilter filter() const;
  // Cameras offered in the camera box (the current choice is kept when still offered).
  void setCameras(const QStringList& cameras);
  void clearFilters();

  QComboBox* cameraBox() const { return camera_; }
  QComboBox* verdictBox() const { return verdict_; }
  QComboBox* reviewBox() const { return review_; }
  QLineEdit* tagEdit() const { return tag_; }
  QCheckBox* fromCheck() const { return useFrom_; }
  QDateEdit* fromEdit() const { return from_; }
  QCheckBox* toCheck() const { return useTo_; }
  QDateEdit* toEdit() const { return to_; }

 signals:
  // Emitted once the choice settles (typing in the tag box waits a moment).
  void filterChanged();

 private:
  QCheckBox* useFrom_ = nullptr;
  QDateEdit* from_ = nullptr;
  QCheckBox* useTo_ = nullptr;
  QDateEdit* to_ = nullptr;
  QComboBox* camera_ = nullptr;
  QComboBox* verdict_ = nullptr;
  QComboBox* review_ = nullptr;
  QLineEdit* tag_ = nullptr;
  QTimer tagDelay_;
};

}  // namespace vigil::widgets
