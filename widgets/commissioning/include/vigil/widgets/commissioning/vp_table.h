#pragma once
// The vanishing points of a detection as a compact table for the technician: rank, label,
// where the VP lies and how many lines support it, one row per VP, best first. The rows'
// texts come from the application; a row marked `secondary` (a VP outside the Manhattan
// frame: stairs, escalators, a turned wall) is shown in italics and dimmed, with its note as
// tooltip. Selecting a row emits the VP's index (its row), clearing the selection -1.

#include <QString>
#include <QTableWidget>
#include <QVector>

namespace vigil::widgets {

struct VpTableRow {
  QString rank, label, where, support;
  QString note;  // tooltip of the whole row (empty: none)
  bool secondary = false;
};

class VpTable : public QTableWidget {
  Q_OBJECT

 public:
  explicit VpTable(QWidget* parent = nullptr);

  // Replaces the rows; the selected row stays selected when it still exists.
  void setRows(const QVector<VpTableRow>& rows);
  const QVector<VpTableRow>& rows() const { return rows_; }
  int selectedVp() const;

 signals:
  void vpSelected(int index);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();

  QVector<VpTableRow> rows_;
};

}  // namespace vigil::widgets
