#include "report_from_store.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include "vigil/core/error.h"

namespace vigil::report {

void checkReportTarget(const QString& pdfPath) {
  checkInput(!pdfPath.isEmpty(), "no PDF file given");
  const QFileInfo info(pdfPath);
  checkInput(!info.exists(), pdfPath.toStdString() + " already exists (a report is never overwritten)");
  const QFileInfo folder(info.absolutePath());
  checkInput(folder.isDir(), "the folder of " + pdfPath.toStdString() + " does not exist");
  checkInput(folder.isWritable(), "the folder of " + pdfPath.toStdString() + " is not writable");
}

ReportResult writeReportFromStore(incidents::IncidentStore& store, const incidents::Actor& actor,
                                  std::int64_t id, const QString& pdfPath,
                                  const std::optional<incidents::ExportResult>& exported,
                                  const std::function<void(double)>& progress) {
  checkReportTarget(pdfPath);
  auto step = [&progress](double f) {
    if (progress) progress(f);
  };
  ReportInput input;
  input.incident = store.get(actor, id, true);
  input.audit = store.audit(actor, id);
  if (exported) {
    input.evidenceFile = QFileInfo(QString::fromStdString(exported->file)).fileName();
    input.manifestSha256 = QString::fromStdString(exported->manifestSha256);
    input.stationKey = QString::fromStdString(exported->stationKeyFingerprint);
  }
  input.preparedBy = QString::fromStdString(actor.name());
  input.preparedAt = QString::fromStdString(store.now());
  // A file by its name; a log on a server by its URI without the password.
  input.database = store.isPostgres() ? QString::fromStdString(store.displayName())
                                      : QFileInfo(QString::fromStdString(store.path())).fileName();
  step(0.1);
  ReportResult result;
  result.pages = IncidentReportWriter::write(input, pdfPath, [&step](double f) { step(0.1 + 0.85 * f); });
  QFile written(pdfPath);
  if (!written.open(QIODevice::ReadOnly))
    throw OutputError("cannot read back " + pdfPath.toStdString() + ": " + written.errorString().toStdString());
  QCryptographicHash hash(QCryptographicHash::Sha256);
  hash.addData(&written);
  result.file = pdfPath;
  result.sha256 = QString::fromLatin1(hash.result().toHex());
  store.recordReport(actor, id, QFileInfo(pdfPath).fileName().toStdString(), result.sha256.toStdString());
  step(1.0);
  return result;
}

}  // namespace vigil::report
