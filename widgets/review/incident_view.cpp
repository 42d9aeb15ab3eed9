#include "vigil/widgets/review/incident_view.h"
#include "vigil/widgets/common/headline_label.h"

#include <QEvent>
#include <QFontDatabase>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QStringList>
#include <QLineEdit>
#include <QLocale>
#include <QPainter>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QResizeEvent>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "vigil/widgets/analysis/normal_map_view.h"
#include "vigil/widgets/common/shown_text.h"
#include "vigil/widgets/analysis/verdict_panel.h"

namespace vigil::widgets {

namespace {

using incidents::ReviewState;

QString q(const std::string& text) { return QString::fromStdString(text); }

QString frameTitle(const QString& name) {
  if (name == QLatin1String("ambient")) return IncidentView::tr("Ambient (lights off)");
  if (name.startsWith(QLatin1String("light"))) return IncidentView::tr("Light %1 on").arg(name.mid(5));
  return name;
}

QString reviewText(ReviewState state) {
  switch (state) {
    case ReviewState::New: return IncidentView::tr("new");
    case ReviewState::Reviewed: return IncidentView::tr("reviewed");
    case ReviewState::Escalated: return IncidentView::tr("escalated");
  }
  return {};
}

// The frame with the operator's region drawn on it, at full resolution.
QImage frameWithRoi(const QImage& frame, const cv::Rect& roi) {
  if (frame.isNull()) return {};
  QImage shown = frame.convertToFormat(QImage::Format_RGB32);
  if (roi.area() > 0) {
    QPainter p(&shown);
    QPen pen(QColor(0xff, 0xd5, 0x4f));
    pen.setWidth(std::max(1, frame.width() / 320));
    p.setPen(pen);
    p.drawRect(QRect(roi.x, roi.y, roi.width, roi.height));
  }
  return shown;
}

// A headline's camera name, and one tag, at most this many characters: a word longer than
// its label cannot wrap, and would widen the whole review screen.
constexpr int kHeadlineChars = 48;
constexpr int kTagChars = 48;

// The tags one by one, each bounded, ", " between them so the label wraps between tags.
QString tagsLine(const std::string& tags) {
  QStringList shown;
  std::size_t at = 0;
  while (at <= tags.size() && shown.size() < 20) {
    const std::size_t comma = std::min(tags.find(',', at), tags.size());
    shown << shownLine(tags.substr(at, comma - at), kTagChars);
    at = comma + 1;
  }
  if (at <= tags.size()) shown << QStringLiteral("…");
  return shown.join(QStringLiteral(", "));
}

// A stored frame that shrinks with the window (down to a thumbnail) instead of holding the
// evidence tab at three full-width pictures: on a 1600-pixel screen those squeezed the
// incident list to a third of the window.
class FramePicture : public QLabel {
 public:
  FramePicture(QImage image, QWidget* parent) : QLabel(parent), image_(std::move(image)) {
    setAlignment(Qt::AlignCenter);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
    rescale(kPreferredWidth);
  }
  QSize sizeHint() const override { return sized(kPreferredWidth); }
  QSize minimumSizeHint() const override { return sized(kSmallestWidth); }
  // The row is as tall as the pictures at their width, with no band of space around them.
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override { return sized(std::clamp(w, kSmallestWidth, kPreferredWidth)).height(); }

 protected:
  void resizeEvent(QResizeEvent* e) override {
    QLabel::resizeEvent(e);
    rescale(std::clamp(width(), kSmallestWidth, kPreferredWidth));
  }

 private:
  static constexpr int kPreferredWidth = 300, kSmallestWidth = 120;
  QSize sized(int w) const {
    return image_.isNull() ? QSize(w, w * 3 / 4) : QSize(w, w * image_.height() / std::max(1, image_.width()));
  }
  void rescale(int w) {
    if (image_.isNull() || (!pixmap().isNull() && pixmap().width() == w)) return;
    setPixmap(QPixmap::fromImage(image_.scaledToWidth(w, Qt::SmoothTransformation)));
  }
  QImage image_;
};

QTreeWidget* makeTree(QWidget* parent, int columns) {
  auto* tree = new QTreeWidget(parent);
  tree->setColumnCount(columns);
  tree->setRootIsDecorated(false);
  tree->setAlternatingRowColors(true);
  tree->setUniformRowHeights(true);
  tree->setSelectionMode(QAbstractItemView::ExtendedSelection);
  return tree;
}

}  // namespace

IncidentView::IncidentView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  // Every label here shows stored text: plain text, never markup (issue 19).
  title_ = new HeadlineLabel(1.3, this);
  plainLabel(title_);
  title_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(title_);
  facts_ = plainLabel(new QLabel(this));
  facts_->setWordWrap(true);
  facts_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(facts_);

  auto* actions = new QHBoxLayout;
  reviewed_ = new QPushButton(this);
  escalate_ = new QPushButton(this);
  hold_ = new QPushButton(this);
  export_ = new QPushButton(this);
  for (QPushButton* b : {reviewed_, escalate_, hold_, export_}) actions->addWidget(b);
  exportBar_ = new QProgressBar(this);
  exportBar_->setRange(0, 100);
  exportBar_->setMaximumWidth(200);
  exportBar_->hide();
  actions->addWidget(exportBar_);
  exportText_ = plainLabel(new QLabel(this));
  exportText_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  actions->addWidget(exportText_, 1);
  layout->addLayout(actions);

  tabs_ = new QTabWidget(this);
  // Evidence: the frames above the maps, the verdict beside them.
  auto* evidence = new QSplitter(Qt::Horizontal, tabs_);
  auto* left = new QWidget(evidence);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  framesBox_ = new QWidget(left);
  new QGridLayout(framesBox_);
  leftLayout->addWidget(framesBox_);
  maps_ = new NormalMapView(left);
  leftLayout->addWidget(maps_, 1);
  verdict_ = new VerdictPanel(evidence);
  // Wide enough for the template names and distances of its chart.
  verdict_->setMinimumWidth(verdict_->fontMetrics().horizontalAdvance(QStringLiteral("half-cylinder")) * 3);
  evidence->addWidget(left);
  evidence->addWidget(verdict_);
  evidence->setStretchFactor(0, 3);
  evidence->setStretchFactor(1, 1);
  tabs_->addTab(evidence, QString());

  auto* notesPage = new QWidget(tabs_);
  auto* notesLayout = new QVBoxLayout(notesPage);
  tags_ = plainLabel(new QLabel(notesPage));
  tags_->setWordWrap(true);
  tags_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  notesLayout->addWidget(tags_);
  notes_ = new QPlainTextEdit(notesPage);
  notes_->setReadOnly(true);
  notesLayout->addWidget(notes_, 1);
  auto* noteRow = new QHBoxLayout;
  note_ = new QLineEdit(notesPage);
  note_->setMaxLength(10000);
  addNote_ = new QPushButton(notesPage);
  noteRow->addWidget(note_, 1);
  noteRow->addWidget(addNote_);
  notesLayout->addLayout(noteRow);
  tabs_->addTab(notesPage, QString());

  hashes_ = makeTree(tabs_, 4);
  tabs_->addTab(hashes_, QString());
  auditPage_ = audit_ = makeTree(tabs_, 5);
  tabs_->addTab(audit_, QString());
  layout->addWidget(tabs_, 1);

  connect(reviewed_, &QPushButton::clicked, this, [this] { emit reviewRequested(id_, ReviewState::Reviewed); });
  connect(escalate_, &QPushButton::clicked, this, [this] { emit reviewRequested(id_, ReviewState::Escalated); });
  connect(hold_, &QPushButton::clicked, this, [this] { emit holdRequested(id_, !held_); });
  connect(export_, &QPushButton::clicked, this, [this] { emit exportRequested(id_); });
  connect(addNote_, &QPushButton::clicked, this, &IncidentView::submitNote);
  connect(note_, &QLineEdit::returnPressed, this, &IncidentView::submitNote);
  retranslate();
  clear();
}

void IncidentView::retranslate() {
  reviewed_->setText(tr("Mark &reviewed"));
  escalate_->setText(tr("&Escalate"));
  export_->setText(tr("E&xport evidence…"));
  addNote_->setText(tr("Add note"));
  note_->setPlaceholderText(tr("A note for the log (kept verbatim, signed with your name and the time)"));
  tabs_->setTabText(0, tr("Evidence"));
  tabs_->setTabText(1, tr("Notes and tags"));
  tabs_->setTabText(2, tr("Hashes"));
  tabs_->setTabText(3, tr("Audit trail"));
  hashes_->setHeaderLabels({tr("Evidence"), tr("Format"), tr("Size"), tr("SHA-256")});
  audit_->setHeaderLabels({tr("#"), tr("Time (UTC)"), tr("User"), tr("Action"), tr("Detail")});
  updateActions();
}

void IncidentView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void IncidentView::updateActions() {
  hold_->setText(held_ ? tr("Release &hold") : tr("Evidence &hold"));
  for (QPushButton* b : {reviewed_, escalate_, hold_, export_}) {
    b->setVisible(supervisor_);
    b->setEnabled(hasIncident_);
  }
  reviewed_->setEnabled(hasIncident_ && review_ != ReviewState::Reviewed);
  escalate_->setEnabled(hasIncident_ && review_ != ReviewState::Escalated);
  addNote_->setEnabled(hasIncident_);
  note_->setEnabled(hasIncident_);
  const int auditIndex = tabs_->indexOf(auditPage_);
  tabs_->setTabVisible(auditIndex, supervisor_);
}

void IncidentView::setSupervisorActions(bool shown) {
  supervisor_ = shown;
  if (!shown) {
    exportBar_->hide();
    exportText_->clear();
  }
  updateActions();
}

void IncidentView::clear() {
  id_ = 0;
  hasIncident_ = false;
  held_ = false;
  title_->setText(tr("No incident selected"));
  facts_->clear();
  for (QLabel* l : frameLabels_) delete l;
  frameLabels_.clear();
  maps_->clear();
  verdict_->clear();
  notes_->clear();
  storedNotes_.clear();
  tags_->clear();
  hashes_->clear();
  audit_->clear();
  updateActions();
}

void IncidentView::showLoading(qint64 id) {
  clear();
  id_ = id;
  title_->setText(tr("Loading incident %1…").arg(id));
}

void IncidentView::showError(const QString& message) {
  clear();
  title_->setText(message);
}

void IncidentView::setIncident(const IncidentDetails& d) {
  clear();
  const incidents::Incident& inc = d.incident;
  const incidents::IncidentSummary& s = inc.summary;
  id_ = s.id;
  hasIncident_ = true;
  held_ = s.hold;
  review_ = s.review;
  // Bounded further than a cell: the headline's large type must fit beside the evidence.
  title_->setText(tr("Incident %1 · %2").arg(s.id).arg(shownLine(s.camera, kHeadlineChars)));
  title_->setToolTip(plainToolTip(shownLine(s.camera, 500)));
  // One arg() call: stored text is shown verbatim, even when it holds "%3".
  QString facts = tr("%1 UTC · raised by %2 · region %3×%4 at (%5, %6) · review: %7")
                      .arg(shownLine(s.time), shownLine(s.operatorName), QString::number(inc.roi.width),
                           QString::number(inc.roi.height), QString::number(inc.roi.x),
                           QString::number(inc.roi.y), reviewText(s.review));
  if (s.hold) facts += tr(" · ON EVIDENCE HOLD");
  facts_->setText(facts);

  auto* grid = static_cast<QGridLayout*>(framesBox_->layout());
  for (int i = 0; i < d.frames.size(); ++i) {
    auto* caption = plainLabel(new QLabel(frameTitle(shownLine(d.frames[i].first, 64)), framesBox_));
    auto* picture = new FramePicture(frameWithRoi(d.frames[i].second, inc.roi), framesBox_);
    picture->setToolTip(plainToolTip(frameTitle(d.frames[i].first)));
    grid->addWidget(caption, 0, i);
    grid->addWidget(picture, 1, i);
    frameLabels_ << caption << picture;
  }
  if (d.maps.mask.empty()) {
    maps_->setPlaceholder(tr("No normal maps stored with this incident"));
  } else {
    maps_->setNormalMap(d.maps);
    maps_->setCaption(tr("Stored maps %1 × %2 · %3 % valid")
                          .arg(d.maps.width())
                          .arg(d.maps.height())
                          .arg(QLocale().toString(100.0 * d.maps.validFraction(), 'f', 0)));
  }
  if (d.account) {
    verdict_->showVerdict(*d.account, d.distances);
  } else {
    vigil::VerdictLabel label = vigil::VerdictLabel::Uncertain;
    for (vigil::VerdictLabel l : {vigil::VerdictLabel::Knife, vigil::VerdictLabel::Umbrella})
      if (s.verdict == vigil::toString(l)) label = l;
    verdict_->showStoredVerdict(label, s.confidence, shownLine(inc.reason, 400), d.distances);
  }
  // The log keeps the maps, not the profile drawn from them at the workstation.
  verdict_->showNoProfile(tr("The profile across the item is not kept in the incident log; the stored maps "
                             "show the normals."));

  tags_->setText(tr("Tags: %1").arg(inc.tags.empty() ? tr("none") : tagsLine(inc.tags)));
  storedNotes_ = q(inc.notes);
  notes_->setPlainText(shownText(inc.notes));

  auto* record =
      new QTreeWidgetItem(hashes_, {tr("record"), tr("canonical row"), QString(), shownLine(inc.recordSha256, 64)});
  record->setToolTip(3, plainToolTip(shownLine(inc.recordSha256, 64)));
  for (const incidents::EvidenceBlob& b : inc.evidence) {
    auto* item = new QTreeWidgetItem(
        hashes_, {shownLine(b.name, 64), shownLine(b.format, 16), tr("%1 × %2").arg(b.width).arg(b.height),
                  shownLine(b.sha256, 64)});
    item->setToolTip(3, plainToolTip(shownLine(b.sha256, 64)));
  }
  // The hashes in full (the last column takes the rest of the width), in a fixed-pitch font.
  const QFont fixed = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  for (int i = 0; i < hashes_->topLevelItemCount(); ++i) hashes_->topLevelItem(i)->setFont(3, fixed);
  for (int c = 0; c < 3; ++c) hashes_->resizeColumnToContents(c);
  for (const incidents::AuditRow& r : d.audit) {
    auto* item = new QTreeWidgetItem(
        audit_, {QString::number(r.seq), shownLine(r.time), shownLine(r.actor), shownLine(r.action), shownLine(r.detail)});
    item->setToolTip(4, plainToolTip(tr("%1\nsha256 %2\nprevious %3").arg(q(r.detail), q(r.sha256), q(r.prevSha256))));
  }
  for (int c = 0; c < 4; ++c) audit_->resizeColumnToContents(c);
  updateActions();
}

int IncidentView::frameCount() const { return static_cast<int>(frameLabels_.size() / 2); }

QString IncidentView::titleText() const { return title_->text(); }

QString IncidentView::notesText() const { return storedNotes_; }

QString IncidentView::shownNotesText() const { return notes_->toPlainText(); }

void IncidentView::submitNote() {
  const QString text = note_->text();
  if (!hasIncident_ || text.trimmed().isEmpty()) return;
  emit noteRequested(id_, text);
  note_->clear();
}

void IncidentView::showExportProgress(double fraction, const QString& text) {
  exportBar_->show();
  exportBar_->setValue(qBound(0, qRound(fraction * 100), 100));
  exportText_->setText(text);
  export_->setEnabled(false);
}

void IncidentView::showExportFinished(bool ok, const QString& message) {
  exportBar_->setVisible(ok);
  if (ok) exportBar_->setValue(100);
  exportText_->setText(message);
  updateActions();
}

}  // namespace vigil::widgets
