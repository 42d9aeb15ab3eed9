#pragma once
// The rows of the review screen's incident browser: a table model over the incident log
// that never holds all rows. It asks the store for pages of kPageSize (the store's list with
// limit/offset and the column order), on the store's thread, only for the rows a view asks
// to show; rows not fetched yet show "…" until their page arrives. A bounded number of pages
// is kept; the farthest are dropped first. Sorting a column re-orders in the store.

#include <QAbstractTableModel>
#include <QHash>
#include <QSet>
#include <QThreadPool>

#include <functional>
#include <optional>

#include "vigil/incidents/incident.h"

namespace vigil::gui {

class IncidentTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  static constexpr int kPageSize = 100;
  static constexpr int kMaxCachedPages = 12;
  enum Column { Id, Time, Camera, Verdict, Confidence, Review, Hold, Operator, ColumnCount };

  // Reads one page; runs on `pool` (the thread that owns the store). Throws on failure.
  using PageFetch = std::function<incidents::IncidentPage(const incidents::IncidentFilter&)>;

  IncidentTableModel(PageFetch fetch, QThreadPool* pool, QObject* parent = nullptr);
  ~IncidentTableModel() override;  // waits for a fetch in progress

  // New filters (paging and order are the model's): back to the first page.
  void setFilter(const incidents::IncidentFilter& filter);
  // Fetches the cached pages again (after a review action), keeping the rows in place.
  void refresh();

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
  void sort(int column, Qt::SortOrder order) override;

  // The summary of `row` once its page is here.
  std::optional<incidents::IncidentSummary> summaryAt(int row) const;
  // The row of incident `id` among the fetched pages, or -1.
  int rowOf(qint64 id) const;
  qint64 total() const { return total_; }
  bool loading() const { return !pending_.isEmpty(); }
  // What was asked of the store (tests: only pages, never everything).
  int fetchCount() const { return fetchCount_; }
  int largestFetch() const { return largestFetch_; }
  int cachedPages() const { return static_cast<int>(pages_.size()); }

 signals:
  void pageLoaded(int page);
  void fetchFailed(const QString& message);

 private:
  void requestPage(int page) const;
  void pageArrived(quint64 generation, int page, const incidents::IncidentPage& result);
  void dropFarPages(int around);
  incidents::IncidentFilter pageFilter(int page) const;

  PageFetch fetch_;
  QThreadPool* pool_;
  incidents::IncidentFilter filter_;
  qint64 total_ = 0;
  bool started_ = false;
  quint64 generation_ = 0;  // results of an older filter or order are ignored
  QHash<int, std::vector<incidents::IncidentSummary>> pages_;
  mutable QSet<int> pending_;
  mutable int fetchCount_ = 0;
  mutable int largestFetch_ = 0;
  std::shared_ptr<int> alive_;  // results arriving after destruction are dropped
};

}  // namespace vigil::gui
