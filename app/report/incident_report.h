#pragma once
// The PDF report of one incident (QPdfWriter, A4): what a supervisor hands to the police
// with the signed evidence file. Summary, verdict with confidence, template distances and
// reason; the frames with the operator's region; the normal maps in false colour; notes and
// tags; every evidence hash and the record hash; the signed evidence file's manifest hash
// and station key when one was exported with it; the incident's audit trail.
// Needs a QGuiApplication (fonts); any thread.

#include <QCoreApplication>
#include <QString>
#include <functional>
#include <vector>

#include "vigil/incidents/incident.h"

namespace vigil::report {

// What the report shows, as read from the store.
struct ReportInput {
  incidents::Incident incident;           // with the blobs' bytes (frames and maps are drawn)
  std::vector<incidents::AuditRow> audit;  // the incident's audit rows
  QString evidenceFile, manifestSha256, stationKey;  // empty without an evidence file
  QString preparedBy, preparedAt;                     // user name, UTC time
  QString database;                                   // file name of the incident log
};

class IncidentReportWriter {
  Q_DECLARE_TR_FUNCTIONS(vigil::report::IncidentReportWriter)

 public:
  // Writes the report to `path` (through a temporary file renamed at the end: no partial
  // PDF is left behind). Returns the number of pages. `progress` gets [0, 1]. Throws
  // InputError for an existing file or no path, OutputError when it cannot be written.
  static int write(const ReportInput& report, const QString& path,
                   const std::function<void(double)>& progress = {});
};

}  // namespace vigil::report
