#include "incident_table_model.h"

#include <QColor>
#include <QFutureWatcher>
#include <QLocale>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

#include "vigil/widgets/common/shown_text.h"

namespace vigil::gui {

namespace {

using incidents::SortKey;

struct Fetched {
  incidents::IncidentPage page;
  QString error;
};

SortKey sortKeyOf(int column) {
  switch (column) {
    case IncidentTableModel::Id: return SortKey::Id;
    case IncidentTableModel::Camera: return SortKey::Camera;
    case IncidentTableModel::Verdict: return SortKey::Verdict;
    case IncidentTableModel::Confidence: return SortKey::Confidence;
    case IncidentTableModel::Review: return SortKey::Review;
    case IncidentTableModel::Hold: return SortKey::Hold;
    case IncidentTableModel::Operator: return SortKey::Operator;
    default: return SortKey::Time;
  }
}

QString reviewText(incidents::ReviewState state) {
  switch (state) {
    case incidents::ReviewState::New: return IncidentTableModel::tr("new");
    case incidents::ReviewState::Reviewed: return IncidentTableModel::tr("reviewed");
    case incidents::ReviewState::Escalated: return IncidentTableModel::tr("escalated");
  }
  return {};
}

QString verdictText(const std::string& verdict) {
  if (verdict == "knife") return IncidentTableModel::tr("knife");
  if (verdict == "umbrella") return IncidentTableModel::tr("umbrella");
  if (verdict == "uncertain") return IncidentTableModel::tr("uncertain");
  return widgets::shownLine(verdict, 40);  // another analysis label, as stored
}

}  // namespace

IncidentTableModel::IncidentTableModel(PageFetch fetch, QThreadPool* pool, QObject* parent)
    : QAbstractTableModel(parent), fetch_(std::move(fetch)), pool_(pool) {}

IncidentTableModel::~IncidentTableModel() {
  for (auto* watcher : findChildren<QFutureWatcher<Fetched>*>()) watcher->waitForFinished();
}

incidents::IncidentFilter IncidentTableModel::pageFilter(int page) const {
  incidents::IncidentFilter f = filter_;
  f.limit = kPageSize;
  f.offset = page * kPageSize;
  return f;
}

void IncidentTableModel::setFilter(const incidents::IncidentFilter& filter) {
  beginResetModel();
  const SortKey sortBy = filter_.sortBy;
  const bool ascending = filter_.ascending;
  filter_ = filter;
  filter_.sortBy = sortBy;
  filter_.ascending = ascending;
  started_ = true;
  ++generation_;
  pages_.clear();
  pending_.clear();
  total_ = 0;
  endResetModel();
  requestPage(0);
}

void IncidentTableModel::sort(int column, Qt::SortOrder order) {
  const SortKey key = sortKeyOf(column);
  const bool ascending = order == Qt::AscendingOrder;
  if (!started_) {  // the view's first sort, before any filter: only the order is kept
    filter_.sortBy = key;
    filter_.ascending = ascending;
    return;
  }
  if (key == filter_.sortBy && ascending == filter_.ascending) return;
  beginResetModel();
  filter_.sortBy = key;
  filter_.ascending = ascending;
  ++generation_;
  pages_.clear();
  pending_.clear();
  endResetModel();
  requestPage(0);
}

void IncidentTableModel::refresh() {
  ++generation_;
  pending_.clear();
  QList<int> cached = pages_.keys();
  if (cached.isEmpty()) cached << 0;
  for (int page : cached) requestPage(page);
}

void IncidentTableModel::requestPage(int page) const {
  if (pending_.contains(page) || !pool_) return;
  pending_.insert(page);
  ++fetchCount_;
  largestFetch_ = std::max(largestFetch_, kPageSize);
  auto* self = const_cast<IncidentTableModel*>(this);
  auto* watcher = new QFutureWatcher<Fetched>(self);
  const quint64 generation = generation_;
  connect(watcher, &QFutureWatcher<Fetched>::finished, self, [self, watcher, generation, page] {
    const Fetched fetched = watcher->result();
    watcher->deleteLater();
    if (generation != self->generation_) return;  // an older filter or order
    self->pending_.remove(page);
    if (!fetched.error.isEmpty()) {
      emit self->fetchFailed(fetched.error);
      return;
    }
    self->pageArrived(generation, page, fetched.page);
  });
  watcher->setFuture(QtConcurrent::run(pool_, [fetch = fetch_, filter = pageFilter(page)]() -> Fetched {
    Fetched out;
    try {
      out.page = fetch(filter);
    } catch (const std::exception& e) {
      out.error = QString::fromUtf8(e.what());
    }
    return out;
  }));
}

void IncidentTableModel::pageArrived(quint64, int page, const incidents::IncidentPage& result) {
  const qint64 oldTotal = total_;
  if (result.total != oldTotal) {
    // The number of rows changed (first page, or a review action moved rows out of the
    // filter): start over with the new count, keeping this page.
    beginResetModel();
    total_ = result.total;
    pages_.clear();
    pages_.insert(page, result.incidents);
    endResetModel();
  } else {
    pages_.insert(page, result.incidents);
    const int first = page * kPageSize;
    const int last = std::min<qint64>(total_, first + kPageSize) - 1;
    if (last >= first) emit dataChanged(index(first, 0), index(last, ColumnCount - 1));
  }
  dropFarPages(page);
  emit pageLoaded(page);
}

void IncidentTableModel::dropFarPages(int around) {
  while (pages_.size() > kMaxCachedPages) {
    int farthest = around;
    for (auto it = pages_.cbegin(); it != pages_.cend(); ++it)
      if (std::abs(it.key() - around) > std::abs(farthest - around)) farthest = it.key();
    if (farthest == around) break;
    pages_.remove(farthest);
  }
}

int IncidentTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(std::min<qint64>(total_, INT_MAX));
}

int IncidentTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

std::optional<incidents::IncidentSummary> IncidentTableModel::summaryAt(int row) const {
  if (row < 0) return std::nullopt;
  const auto it = pages_.constFind(row / kPageSize);
  if (it == pages_.cend()) return std::nullopt;
  const std::size_t at = static_cast<std::size_t>(row % kPageSize);
  if (at >= it->size()) return std::nullopt;
  return (*it)[at];
}

int IncidentTableModel::rowOf(qint64 id) const {
  for (auto it = pages_.cbegin(); it != pages_.cend(); ++it)
    for (std::size_t i = 0; i < it->size(); ++i)
      if ((*it)[i].id == id) return it.key() * kPageSize + static_cast<int>(i);
  return -1;
}

QVariant IncidentTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const std::optional<incidents::IncidentSummary> s = summaryAt(index.row());
  if (!s) {
    if (role == Qt::DisplayRole) {
      requestPage(index.row() / kPageSize);
      return index.column() == 0 ? QStringLiteral("…") : QString();
    }
    return {};
  }
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case Id: return QString::number(s->id);
      // Stored text: controls, bidi overrides and length made harmless (cells are plain text).
      case Time: return widgets::shownLine(s->time).replace(QLatin1Char('T'), QLatin1Char(' '));
      case Camera: return widgets::shownLine(s->camera);
      case Verdict: return verdictText(s->verdict);
      case Confidence: return QLocale().toString(s->confidence * 100.0, 'f', 0) + QStringLiteral(" %");
      case Review: return reviewText(s->review);
      case Hold: return s->hold ? tr("hold") : QString();
      case Operator: return widgets::shownLine(s->operatorName);
      default: return {};
    }
  }
  if (role == Qt::TextAlignmentRole && (index.column() == Id || index.column() == Confidence))
    return int(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::ForegroundRole && index.column() == Verdict) {
    if (s->verdict == "knife") return QColor(0xff, 0x6b, 0x6b);
    if (s->verdict == "umbrella") return QColor(0x6b, 0xd0, 0x8a);
  }
  if (role == Qt::UserRole) return QVariant::fromValue<qint64>(s->id);
  return {};
}

QVariant IncidentTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Id: return tr("Id");
    case Time: return tr("Time (UTC)");
    case Camera: return tr("Camera");
    case Verdict: return tr("Verdict");
    case Confidence: return tr("Confidence");
    case Review: return tr("Review");
    case Hold: return tr("Hold");
    case Operator: return tr("Raised by");
    default: return {};
  }
}

}  // namespace vigil::gui
