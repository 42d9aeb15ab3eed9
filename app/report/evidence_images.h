#pragma once
// The stored evidence of an incident as pictures: the frames as QImages and the normal maps
// as an engine NormalMap, decoded from the blobs (their bytes must have been read). Used by
// the PDF report and the review screen; any thread (QImage only, no QPixmap).

#include <QImage>
#include <QPair>
#include <QString>
#include <QVector>

#include "vigil/incidents/incident.h"
#include "vigil/photometric/normal_map.h"

namespace vigil::report {

// 8-bit grey, BGR or BGRA, or 16-bit (scaled by its maximum) → a QImage owning its pixels.
// Null for an empty or float image.
QImage toImage(const cv::Mat& image);

// "ambient", "light1", ... in stored order. Blobs that do not decode are skipped and named
// in `problems` when given.
QVector<QPair<QString, QImage>> frameImages(const incidents::Incident& incident,
                                            QStringList* problems = nullptr);

// nx, ny, nz, albedo and mask; an empty map when the incident stores none (or they do not
// match in size).
NormalMap normalMapOf(const incidents::Incident& incident, QStringList* problems = nullptr);

// Template distances from the stored JSON object ({"half-cylinder": 0.1, ...}); non-numbers
// are skipped.
QMap<QString, double> distancesOf(const incidents::Incident& incident);

// False colour for a float map (display only): blue–white–red for signed values, dark
// blue–green–yellow for 0..1, grey for albedo; invalid pixels (mask 0) dark grey.
enum class Ramp { Diverging, Sequential, Grey };
QImage mapImage(const cv::Mat& values, const cv::Mat& mask, Ramp ramp, double low, double high);

}  // namespace vigil::report
