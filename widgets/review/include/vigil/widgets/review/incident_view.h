#pragma once
// One incident of the log as the supervisor reviews it: who, when, which camera; the
// frames with the operator's region; the normal maps; the verdict with its confidence,
// distances and reason; notes and tags; the evidence hashes; the incident's audit trail.
// The review actions (mark reviewed, escalate, hold, export) are buttons that emit
// requests; the app decides whether the user may (the store enforces it) and hides them
// for users who may not. It shows what it is given and computes nothing.

#include <QImage>
#include <QMap>
#include <QPair>
#include <QString>
#include <QVector>
#include <QWidget>
#include <optional>
#include <vector>

#include "vigil/incidents/incident.h"
#include "vigil/photometric/normal_map.h"
#include "vigil/record/analysis_record.h"

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTreeWidget;

namespace vigil::widgets {

class NormalMapView;
class VerdictPanel;

// What the app read from the store and decoded for display.
struct IncidentDetails {
  incidents::Incident incident;               // evidence listed without its bytes
  QVector<QPair<QString, QImage>> frames;     // "ambient", "light1", ... as display images
  vigil::NormalMap maps;                      // nx, nz, albedo, mask (empty without maps)
  QMap<QString, double> distances;            // per template, from the stored JSON
  // The engine's account of the verdict (incident.analysisJson), worded in the reader's
  // language; empty for incidents stored before it was kept (their reason is shown as stored).
  std::optional<vigil::VerdictAccount> account;
  std::vector<incidents::AuditRow> audit;     // empty when the user may not read it
};

class IncidentView : public QWidget {
  Q_OBJECT

 public:
  explicit IncidentView(QWidget* parent = nullptr);

  void setIncident(const IncidentDetails& details);
  // "Loading incident 12…" until setIncident; clear(): nothing selected.
  void showLoading(qint64 id);
  void showError(const QString& message);
  void clear();
  qint64 incidentId() const { return id_; }

  // Review, escalate, hold, export and the audit trail: supervisors and admins only.
  void setSupervisorActions(bool shown);
  bool supervisorActionsShown() const { return supervisor_; }
  // Export progress in [0, 1] with a line of text; finished with a message (or an error).
  void showExportProgress(double fraction, const QString& text);
  void showExportFinished(bool ok, const QString& message);

  // For tests and the window's shortcuts.
  QString titleText() const;
  QPushButton* reviewedButton() const { return reviewed_; }
  QPushButton* escalateButton() const { return escalate_; }
  QPushButton* holdButton() const { return hold_; }
  QPushButton* exportButton() const { return export_; }
  QPushButton* noteButton() const { return addNote_; }
  QLineEdit* noteEdit() const { return note_; }
  QProgressBar* exportBar() const { return exportBar_; }
  QTabWidget* tabs() const { return tabs_; }
  QTreeWidget* auditTree() const { return audit_; }
  QTreeWidget* hashTree() const { return hashes_; }
  VerdictPanel* verdictPanel() const { return verdict_; }
  NormalMapView* mapView() const { return maps_; }
  int frameCount() const;
  // The shown incident's notes as stored (verbatim: what a note added here keeps).
  QString notesText() const;
  // The notes as the screen shows them: controls made visible, bidi overrides made harmless
  // (an RTL override in a note must not reorder what follows it).
  QString shownNotesText() const;

 signals:
  void reviewRequested(qint64 id, vigil::incidents::ReviewState state);
  void holdRequested(qint64 id, bool hold);
  void noteRequested(qint64 id, const QString& text);
  void exportRequested(qint64 id);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void updateActions();
  void submitNote();

  qint64 id_ = 0;
  bool supervisor_ = false;
  bool hasIncident_ = false;
  bool held_ = false;
  incidents::ReviewState review_ = incidents::ReviewState::New;
  QLabel* title_ = nullptr;
  QLabel* facts_ = nullptr;
  QPushButton* reviewed_ = nullptr;
  QPushButton* escalate_ = nullptr;
  QPushButton* hold_ = nullptr;
  QPushButton* export_ = nullptr;
  QProgressBar* exportBar_ = nullptr;
  QLabel* exportText_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QWidget* framesBox_ = nullptr;
  QVector<QLabel*> frameLabels_;
  NormalMapView* maps_ = nullptr;
  VerdictPanel* verdict_ = nullptr;
  QPlainTextEdit* notes_ = nullptr;
  QString storedNotes_;
  QLabel* tags_ = nullptr;
  QLineEdit* note_ = nullptr;
  QPushButton* addNote_ = nullptr;
  QTreeWidget* hashes_ = nullptr;
  QTreeWidget* audit_ = nullptr;
  QWidget* auditPage_ = nullptr;
};

}  // namespace vigil::widgets
