#pragma once
// The engine's verdict in the reader's language: the engine keeps its reasons in English with
// a reason code and the numbers they quote (VerdictAccount); these words are made from the
// code and the numbers when they are shown, so a French operator's incident reads in English
// to an English supervisor and the other way round.

#include <QString>
#include <QStringList>

#include "vigil/classify/object_classifier.h"
#include "vigil/record/analysis_record.h"

namespace vigil::widgets {

// "KNIFE", "UMBRELLA", "UNCERTAIN" (translated).
QString verdictTitle(VerdictLabel label);
// The reason, from the code and the numbers (translated, locale's number format).
QString verdictReasonText(const VerdictAccount& account);
// "bench", "shelter", ... (translated).
QString objectClassName(ObjectClass c);
// The class's function and the behaviour around it that should alert the operator (thesis
// table 28), translated from the engine's English table.
QString objectFunctionText(ObjectClass c);
QStringList abnormalBehaviourTexts(ObjectClass c);
// One line for a panel: "Object: bench (92 %) · a seat" and what should alert the operator;
// without a class, why when the item was not measured, else empty.
QString objectLine(const VerdictAccount& account);
// Where the light geometry at the item came from, for the verdict: "Distance from the floor
// under the holder's feet", "Uncalibrated camera: distant lights assumed"...; empty when
// the caller gave it (files, evaluations, older records).
QString geometryLine(GeometrySource source);
// The same with what the depth did: "Distance from depth: 2.41 m", or, when a depth sensor's
// frame was set aside, the geometry used instead and why ("Depth not used: no valid depth on
// the region").
QString geometryLine(const VerdictAccount& account);
// Why a depth frame was not used (translated); empty for None.
QString depthFallbackText(DepthFallback fallback);

}  // namespace vigil::widgets
