#include "vp_rows.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace vigil::gui {

namespace {

// The translation context of the rows' texts.
struct VpRows {
  Q_DECLARE_TR_FUNCTIONS(VpRows)
};

QString labelText(VpLabel label) {
  switch (label) {
    case VpLabel::Tracks: return VpRows::tr("tracks");
    case VpLabel::Horizontal: return VpRows::tr("horizontal");
    case VpLabel::Vertical: return VpRows::tr("vertical");
    case VpLabel::Other: break;
  }
  return VpRows::tr("secondary");
}

QString whereText(const VanishingPoint& vp, int width, int height) {
  const QLocale locale;
  if (vp.atInfinity()) {
    // The direction of its lines in the picture, from the rows, counter-clockwise (y is down).
    const double deg = std::atan2(-vp.y, vp.x) * 180.0 / M_PI;
    return VpRows::tr("at infinity, direction %1° from horizontal").arg(locale.toString(deg, 'f', 1));
  }
  const QString at = VpRows::tr("(%1, %2) px").arg(locale.toString(vp.x, 'f', 0), locale.toString(vp.y, 'f', 0));
  const bool inside = vp.x >= -0.5 && vp.y >= -0.5 && vp.x < width - 0.5 && vp.y < height - 0.5;
  return inside ? at : VpRows::tr("%1, outside the picture").arg(at);
}

}  // namespace

int vpSupport(const VpResult& result, int index) {
  if (index < static_cast<int>(result.support.size())) return result.support[static_cast<size_t>(index)];
  return static_cast<int>(std::count_if(result.lines.begin(), result.lines.end(),
                                        [index](const VpLine& l) { return l.vp == index; }));
}

QVector<widgets::VpTableRow> vpTableRows(const VpResult& result) {
  QVector<widgets::VpTableRow> rows;
  for (int i = 0; i < static_cast<int>(result.vps.size()); ++i) {
    const VanishingPoint& vp = result.vps[static_cast<size_t>(i)];
    widgets::VpTableRow row;
    row.rank = QLocale().toString(i + 1);
    row.label = labelText(vp.label);
    row.where = whereText(vp, result.width, result.height);
    row.support = VpRows::tr("%n line(s)", nullptr, vpSupport(result, i));
    row.secondary = vp.label == VpLabel::Other;
    if (row.secondary)
      row.note = VpRows::tr("Secondary: not part of the Manhattan frame (stairs, escalators, a turned wall)");
    rows.append(row);
  }
  return rows;
}

}  // namespace vigil::gui
