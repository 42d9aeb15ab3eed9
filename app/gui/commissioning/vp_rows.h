#pragma once
// The rows of the VP check's table from one detection (best first, as the engine ranks
// them): rank, label (tracks / horizontal / vertical / secondary), where the VP lies (its
// pixel position, inside or outside the picture, or at infinity with the image direction of
// its lines) and its support (lines). A VP labelled Other is secondary: not part of the
// Manhattan frame (stairs, escalators, a wall turned about the vertical).

#include "vigil/vp/vp_detector.h"
#include "vigil/widgets/commissioning/vp_table.h"

#include <QVector>

namespace vigil::gui {

// The lines assigned to vps[index]: the detector's support count, or counted from its lines
// when the detector gave none.
int vpSupport(const VpResult& result, int index);

QVector<widgets::VpTableRow> vpTableRows(const VpResult& result);

}  // namespace vigil::gui
