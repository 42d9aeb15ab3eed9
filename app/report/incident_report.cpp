#include "incident_report.h"

#include <QFile>
#include <QFileInfo>
#include <QFontMetrics>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>

#include <algorithm>

#include "evidence_images.h"
#include "vigil/core/display_text.h"
#include "vigil/core/error.h"

namespace vigil::report {

namespace {

QString q(const std::string& text) { return QString::fromStdString(text); }
// Stored text as the report prints it: plain text (QPainter never reads markup), with the
// display rules of vigil/core/display_text.h (controls visible, no bidi overrides, bounded).
QString line(const std::string& text, std::size_t maxChars = 500) { return q(displayLine(text, maxChars)); }

// A word too long for a line (a pasted hash, a hostile name) is broken anywhere rather
// than cut off at the margin.
bool hasLongWord(const QString& text) {
  return std::any_of(text.begin(), text.end(), [run = 0](QChar c) mutable {
    run = c.isSpace() ? 0 : run + 1;
    return run > 60;
  });
}

// Lays text and images down the page, starting a new page when one is full.
class PageFlow {
 public:
  PageFlow(QPdfWriter& writer, QPainter& painter, QString footer)
      : writer_(writer), p_(painter), footer_(std::move(footer)) {
    const QRect page = writer_.pageLayout().paintRectPixels(writer_.resolution());
    width_ = page.width();
    bottom_ = page.height() - lineHeight(QFont()) * 2;
    drawFooter();
  }

  int pages() const { return page_; }
  int width() const { return width_; }

  void heading(const QString& text) {
    QFont f = font(13, true);
    space(lineHeight(f) / 2);
    paragraph(text, f);
  }
  // `anywhere`: also break inside long words (hashes, audit details).
  void paragraph(const QString& text, const QFont& f = font(9.5, false), bool anywhere = false) {
    p_.setFont(f);
    const int flags = anywhere ? Qt::TextWrapAnywhere : Qt::TextWordWrap;
    const QRect need = p_.fontMetrics().boundingRect(QRect(0, 0, width_, 100000), flags, text);
    ensure(need.height());
    p_.drawText(QRect(0, y_, width_, need.height()), flags, text);
    y_ += need.height() + lineHeight(f) / 4;
  }
  // Two columns: a label and its value (wrapped).
  void field(const QString& label, const QString& value) {
    const QFont bold = font(9.5, true), plain = font(9.5, false);
    const int labelWidth = width_ / 4;
    p_.setFont(plain);
    const int flags = hasLongWord(value) ? Qt::TextWrapAnywhere : Qt::TextWordWrap;
    const QRect need = p_.fontMetrics().boundingRect(QRect(0, 0, width_ - labelWidth, 100000), flags, value);
    ensure(need.height());
    p_.setFont(bold);
    p_.drawText(QRect(0, y_, labelWidth, need.height()), Qt::TextWordWrap, label);
    p_.setFont(plain);
    p_.drawText(QRect(labelWidth, y_, width_ - labelWidth, need.height()), flags, value);
    y_ += need.height() + lineHeight(plain) / 6;
  }
  // Images side by side with captions under them, scaled to share the width.
  void images(const QVector<QPair<QString, QImage>>& items) {
    if (items.isEmpty()) return;
    const int gap = width_ / 60;
    const int cell = (width_ - gap * (static_cast<int>(items.size()) - 1)) / static_cast<int>(items.size());
    int height = 0;
    for (const auto& [caption, image] : items)
      if (!image.isNull()) height = std::max(height, image.height() * cell / std::max(1, image.width()));
    const QFont f = font(8.5, false);
    ensure(height + lineHeight(f) * 2);
    int x = 0;
    for (const auto& [caption, image] : items) {
      if (!image.isNull()) {
        const int h = image.height() * cell / std::max(1, image.width());
        p_.drawImage(QRect(x, y_, cell, h), image);
      }
      p_.setFont(f);
      p_.drawText(QRect(x, y_ + height, cell, lineHeight(f) * 2), Qt::AlignHCenter | Qt::TextWordWrap, caption);
      x += cell + gap;
    }
    y_ += height + lineHeight(f) * 2;
  }
  void space(int pixels) { y_ += pixels; }

  static QFont font(double points, bool bold) {
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPointSizeF(points);
    f.setBold(bold);
    return f;
  }

 private:
  int lineHeight(const QFont& f) {
    p_.setFont(f);
    return p_.fontMetrics().height();
  }
  void ensure(int height) {
    if (y_ + height <= bottom_ || y_ == 0) return;
    writer_.newPage();
    ++page_;
    y_ = 0;
    drawFooter();
  }
  void drawFooter() {
    const QFont f = font(7.5, false);
    p_.setFont(f);
    const int h = p_.fontMetrics().height();
    p_.drawText(QRect(0, bottom_ + h, width_, h), Qt::AlignLeft, footer_);
    p_.drawText(QRect(0, bottom_ + h, width_, h), Qt::AlignRight,
                IncidentReportWriter::tr("page %1").arg(page_));
  }

  QPdfWriter& writer_;
  QPainter& p_;
  QString footer_;
  int width_ = 0, bottom_ = 0, y_ = 0, page_ = 1;
};

QString frameTitle(const QString& name) {
  if (name == QLatin1String("ambient")) return IncidentReportWriter::tr("Ambient (lights off)");
  if (name.startsWith(QLatin1String("light"))) return IncidentReportWriter::tr("Light %1 on").arg(name.mid(5));
  return name;
}

QImage withRoi(const QImage& frame, const cv::Rect& roi) {
  QImage shown = frame.convertToFormat(QImage::Format_RGB32);
  if (roi.area() > 0) {
    QPainter p(&shown);
    QPen pen(QColor(0xff, 0xb3, 0x00));
    pen.setWidth(std::max(1, frame.width() / 320));
    p.setPen(pen);
    p.drawRect(QRect(roi.x, roi.y, roi.width, roi.height));
  }
  return shown;
}

}  // namespace

int IncidentReportWriter::write(const ReportInput& r, const QString& path,
                                const std::function<void(double)>& progress) {
  auto report = [&progress](double f) {
    if (progress) progress(f);
  };
  checkInput(!path.isEmpty(), "no PDF file given");
  checkInput(!QFileInfo::exists(path), path.toStdString() + " already exists (a report is never overwritten)");
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    throw OutputError("cannot write " + path.toStdString() + ": " + file.errorString().toStdString());
  // Mode 600 like the evidence file, set on the temporary file before any byte of the
  // report is written (the commit renames it with its mode).
  if (!file.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner))
    throw OutputError("cannot make " + path.toStdString() + " owner-only: " + file.errorString().toStdString());
  const incidents::Incident& inc = r.incident;
  const incidents::IncidentSummary& s = inc.summary;
  int pages = 0;
  {
    QPdfWriter writer(&file);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    writer.setResolution(150);
    writer.setTitle(tr("Vigil incident %1").arg(s.id));
    writer.setCreator(QStringLiteral("Vigil"));
    QPainter painter(&writer);
    PageFlow flow(writer, painter, tr("Vigil incident %1 · record %2").arg(s.id).arg(line(inc.recordSha256, 64)));

    flow.paragraph(tr("Incident report %1").arg(s.id), PageFlow::font(18, true));
    flow.field(tr("Time (UTC)"), line(s.time));
    flow.field(tr("Camera"), line(s.camera));
    flow.field(tr("Raised by"), line(s.operatorName));
    flow.field(tr("Region"), tr("%1 × %2 pixels at (%3, %4)").arg(inc.roi.width).arg(inc.roi.height).arg(inc.roi.x).arg(inc.roi.y));
    flow.field(tr("Review state"), q(incidents::toString(s.review)) + (s.hold ? tr(", on evidence hold") : QString()));
    flow.field(tr("Tags"), inc.tags.empty() ? tr("none") : line(inc.tags));
    // The user's and the log's names are outside text too (a user name may hold an RTL override).
    flow.field(tr("Report prepared"),
               tr("%1 UTC by %2 from %3")
                   .arg(r.preparedAt, line(r.preparedBy.toStdString(), 64), line(r.database.toStdString())));

    flow.heading(tr("Verdict"));
    flow.field(tr("Verdict"), line(s.verdict, 40) + (inc.shape.empty() ? QString() : tr(" (shape: %1)").arg(line(inc.shape, 40))));
    flow.field(tr("Confidence"), QLocale().toString(s.confidence * 100.0, 'f', 1) + QStringLiteral(" %"));
    QStringList distances;
    const QMap<QString, double> stored = distancesOf(inc);
    for (auto it = stored.begin(); it != stored.end(); ++it)
      distances << tr("%1: %2").arg(it.key(), QLocale().toString(it.value(), 'f', 4));
    flow.field(tr("Template distances"), distances.isEmpty() ? tr("none stored") : distances.join(QStringLiteral(" · ")));
    flow.field(tr("Reason"), inc.reason.empty() ? tr("none stored") : line(inc.reason, 2000));
    report(0.2);

    flow.heading(tr("Frames (operator's region outlined)"));
    QStringList problems;
    QVector<QPair<QString, QImage>> frames;
    for (const auto& [name, image] : frameImages(inc, &problems)) frames.append({frameTitle(name), withRoi(image, inc.roi)});
    if (frames.isEmpty()) flow.paragraph(tr("no frames stored"));
    flow.images(frames);
    report(0.4);

    const vigil::NormalMap m = normalMapOf(inc, &problems);
    if (!m.mask.empty()) {
      flow.heading(tr("Normal maps (false colour; grey: no valid normal)"));
      QVector<QPair<QString, QImage>> maps;
      if (!m.nx.empty())
        maps.append({tr("N_x, −1 (blue) … +1 (red)"), mapImage(m.nx, m.mask, Ramp::Diverging, -1, 1)});
      if (!m.nz.empty())
        maps.append({tr("N_z, 0 … 1"), mapImage(m.nz, m.mask, Ramp::Sequential, 0, 1)});
      if (!m.albedo.empty()) {
        double low = 0, high = 1;
        cv::minMaxLoc(m.albedo, &low, &high, nullptr, nullptr, m.mask);
        maps.append({tr("Albedo, 0 … %1").arg(QLocale().toString(high, 'g', 3)),
                     mapImage(m.albedo, m.mask, Ramp::Grey, 0, high > 0 ? high : 1)});
      }
      flow.images(maps);
    }
    report(0.6);

    flow.heading(tr("Notes"));
    // Notes are stored verbatim and printed with their line breaks (controls made visible).
    const QString notes = q(displayText(inc.notes));
    flow.paragraph(notes.isEmpty() ? tr("none") : notes, PageFlow::font(9.5, false), hasLongWord(notes));

    flow.heading(tr("Hashes (SHA-256)"));
    flow.field(tr("record"), line(inc.recordSha256, 64));
    for (const incidents::EvidenceBlob& b : inc.evidence)
      flow.field(line(b.name, 64), tr("%1 · %2 × %3 · %4").arg(line(b.format, 16)).arg(b.width).arg(b.height).arg(line(b.sha256, 64)));
    if (!r.evidenceFile.isEmpty()) {
      flow.field(tr("Evidence file"), line(r.evidenceFile.toStdString()));
      flow.field(tr("Manifest"), r.manifestSha256);
      flow.field(tr("Station key"), r.stationKey);
      flow.paragraph(tr("Check the evidence file with: vigil-cli incidents verify FILE (exit code 0: every "
                        "hash and the signature match; 3: the mismatches are listed)."));
    }
    if (!problems.isEmpty()) {
      flow.heading(tr("Evidence that could not be shown"));
      flow.paragraph(problems.join(QLatin1Char('\n')));
    }
    report(0.8);

    flow.heading(tr("Audit trail of this incident"));
    if (r.audit.empty()) flow.paragraph(tr("none available"));
    for (const incidents::AuditRow& a : r.audit)
      flow.paragraph(tr("#%1 %2 %3 %4: %5\nsha256 %6")
                         .arg(a.seq)
                         .arg(line(a.time), line(a.actor), line(a.action), line(a.detail, 2000), line(a.sha256, 64)),
                     PageFlow::font(8, false), true);
    pages = flow.pages();
    if (!painter.end()) throw OutputError("the PDF painter failed on " + path.toStdString());
  }
  if (!file.commit())
    throw OutputError("cannot write " + path.toStdString() + ": " + file.errorString().toStdString());
  report(1.0);
  return pages;
}

}  // namespace vigil::report
