#pragma once
// Danger zones of one camera (SPEC.md "Segmentation": clusters labelled by a technician as
// danger zones feed the alarms). A zone is
//  - a painted polygon (image pixels), or
//  - a colour cluster: the pixels whose nearest FCM centre (of the centres the technician
//    labelled, BGR) is `cluster`, optionally restricted to a polygon. Its pixels are taken
//    from a picture of the empty scene (the background), not from live frames: a person
//    standing on the yellow band hides its colour.
// Zones are kept per camera in one JSON file (format "vigil-zones", version 1):
//   {"format": "vigil-zones", "version": 1, "camera": "platform 2 north",
//    "image_size": [640, 480],
//    "zones": [{"name": "yellow band", "kind": "polygon", "polygon": [[x, y], ...]},
//              {"name": "band colour", "kind": "colour_cluster", "cluster": 2,
//               "centres": [[b, g, r], ...], "polygon": [[x, y], ...]}]}
// Polygon coordinates are pixels of an image_size image, x to the right, y down, the
// pixel (i, j) covering [i, i + 1) x [j, j + 1); a vertex may lie on the image border
// (x = width). Zones apply to a stream of another size with the same aspect ratio by
// scaling (scaledTo).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vigil::zones {

enum class ZoneKind { Polygon, ColourCluster };

const char* toString(ZoneKind kind);  // "polygon", "colour_cluster"

struct Zone {
  std::string name;
  ZoneKind kind = ZoneKind::Polygon;
  // Polygon: the zone (>= 3 vertices, simple, inside the image). ColourCluster: where the
  // cluster counts (empty = the whole image).
  std::vector<cv::Point2d> polygon;
  std::vector<cv::Vec3d> centres;  // ColourCluster: the labelled FCM centres (BGR, 0..255)
  int cluster = -1;                // ColourCluster: index into centres
};

struct CameraZones {
  std::string camera;   // the camera's name, as its FrameSource names it
  cv::Size imageSize;   // size of the image the polygons were drawn on
  std::vector<Zone> zones;

  // InputError naming the zone and what is wrong: empty or duplicate names, fewer than 3
  // vertices, a vertex outside the image or not finite, a self-intersecting or zero-area
  // polygon, a cluster index outside the centres, centres outside 0..255.
  void check() const;
  // The same zones for an image of `size` (polygons scaled). InputError when the aspect
  // ratio differs by more than 1 %.
  CameraZones scaledTo(cv::Size size) const;
};

// JSON text of the zones (checked first), and back. parseZones throws InputError naming
// `what` (a file name) on malformed JSON, a wrong format or version, or invalid zones.
std::string zonesToJson(const CameraZones& zones);
CameraZones parseZones(const std::string& text, const std::string& what = "zones file");

// Reads and checks a zones file (InputError: unreadable or invalid). saveZones writes it
// all-or-nothing (a temporary file renamed over the destination; OutputError on failure).
CameraZones loadZones(const std::string& path);
void saveZones(const CameraZones& zones, const std::string& path);

// Polygon geometry, on vertices in order (the last joins the first).
double polygonArea(const std::vector<cv::Point2d>& polygon);  // signed, shoelace
// Indices (i, j) of two non-adjacent edges that cross or touch (edge i joins vertex i to
// i + 1), or (-1, -1) when the polygon is simple.
std::pair<int, int> firstSelfIntersection(const std::vector<cv::Point2d>& polygon);
// Points on the boundary count as inside.
bool insidePolygon(const std::vector<cv::Point2d>& polygon, cv::Point2d point);
// The part of a convex polygon inside the rectangle [0, w] x [0, h] (Sutherland-Hodgman);
// empty when none.
std::vector<cv::Point2d> clipToImage(const std::vector<cv::Point2d>& polygon, cv::Size size);

// The zone's pixels (CV_8U, 255 inside) on an image of `size`; `background` (8-bit BGR of
// that size) is the empty scene a colour-cluster zone takes its colours from, cleaned by a
// morphological closing and opening (holes and specks of a few pixels); polygon zones
// ignore it. InputError when a colour-cluster zone gets no background.
cv::Mat zoneMask(const Zone& zone, cv::Size size, const cv::Mat& background = cv::Mat());

}  // namespace vigil::zones
