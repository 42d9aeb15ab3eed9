#pragma once
// One place that reads what a report shows from the incident log and writes it, for vigil
// (review screen) and vigil-cli (`incidents export --pdf`): the incident with its blobs,
// its audit rows, the evidence file just exported; then the PDF, audited in the store with
// recordReport (its file name and SHA-256). Supervisor or admin (the store enforces it).

#include <QString>
#include <functional>
#include <optional>

#include "incident_report.h"
#include "vigil/incidents/incident_store.h"

namespace vigil::report {

struct ReportResult {
  QString file;
  QString sha256;
  int pages = 0;
};

// Checks before anything is written that `pdfPath` can be created: not empty, not an
// existing file, in an existing folder. Throws InputError naming the problem.
void checkReportTarget(const QString& pdfPath);

// Reads incident `id` (audited as a view) and its audit rows, writes the PDF and records it.
// `exported`: the evidence file made with it, named in the report. `progress`: [0, 1].
ReportResult writeReportFromStore(incidents::IncidentStore& store, const incidents::Actor& actor,
                                  std::int64_t id, const QString& pdfPath,
                                  const std::optional<incidents::ExportResult>& exported,
                                  const std::function<void(double)>& progress = {});

}  // namespace vigil::report
