#pragma once
// Occupancy of danger zones on a live stream: moving people from background subtraction
// (cv::BackgroundSubtractorMOG2, shadows excluded), their foot points (the bottom centre of
// each foreground blob's bounding box), a simple nearest-foot tracker, and per person and
// zone a hysteresis so that one entry raises one alarm:
//  - Enter when a person's foot has been inside the zone on enterFrames consecutive frames;
//  - Leave when it has then been outside (or unseen) on leaveFrames consecutive frames, or
//    when the stream is closed while someone is inside (close()).
// A track not seen for leaveFrames frames is dropped; until then a blob near its last foot
// point (within `gate` blob heights) continues it, so a person briefly hidden (behind a
// pole, merged with a passer-by) does not raise a second alarm.
// The first warmupFrames frames only teach the background (no alarms); colour-cluster zones
// take their pixels from MOG2's background image at the end of the warm-up.

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vigil/zones/zone.h"

namespace vigil::zones {

struct OccupancyOptions {
  int warmupFrames = 30;       // 2 s at 15 fps
  // MOG2 history (frames); learning rate 1 / history. A person standing still fades into
  // the background after about 0.1 * history frames (7 s at 15 fps), the time MOG2 takes to
  // accept a new colour when 90 % of a pixel's weight must be background.
  int history = 1000;
  double varThreshold = 16.0;  // MOG2 squared Mahalanobis distance for foreground
  int processingWidth = 640;   // frames wider than this are analysed scaled down
  double minBlobFraction = 2e-4;  // smallest person blob, as a fraction of the image area
  int enterFrames = 2;
  int leaveFrames = 8;
  double gate = 0.75;          // track continuation distance, in blob heights
  bool snapshots = true;       // attach the frame to every Enter event

  void check() const;          // InputError on values out of range
};

// A moving person seen in the last frame (frame pixels).
struct Person {
  int track = 0;
  cv::Rect box;
  cv::Point2d foot;
  std::vector<int> zones;  // indices of the zones the person is confirmed inside
};

struct ZoneEvent {
  enum class Kind { Enter, Leave };
  Kind kind = Kind::Enter;
  std::string zone;        // zone name
  int zoneIndex = 0;
  std::string camera;
  int track = 0;           // the person (tracker id)
  long frame = 0;          // frame index in the stream (0-based)
  double time = 0.0;       // s, as given to process()
  cv::Point2d foot;        // frame pixels
  cv::Rect box;
  cv::Mat snapshot;        // Enter: the frame (8-bit BGR) when snapshots are on
};

const char* toString(ZoneEvent::Kind kind);  // "enter", "leave"

class OccupancyMonitor {
 public:
  // InputError on invalid zones or options. Zones are scaled to the stream's frame size
  // on the first frame (same aspect ratio required).
  explicit OccupancyMonitor(CameraZones zones, const OccupancyOptions& options = {});
  ~OccupancyMonitor();
  OccupancyMonitor(const OccupancyMonitor&) = delete;
  OccupancyMonitor& operator=(const OccupancyMonitor&) = delete;

  // One frame (8-bit BGR or grey, all of one size) exposed at `time` seconds; returns the
  // events it raised. InputError on an empty frame or a change of size.
  std::vector<ZoneEvent> process(const cv::Mat& frame, double time);
  // End of stream: Leave for everyone still inside a zone.
  std::vector<ZoneEvent> close(double time);

  bool ready() const;                        // warm-up over
  long frames() const;                       // frames processed
  const std::vector<Person>& people() const; // moving people of the last frame
  const CameraZones& zones() const;          // as scaled to the stream
  // The zone's pixels (frame size), empty before the first frame (colour clusters: before
  // the end of the warm-up).
  cv::Mat zoneMask(int zone) const;
  cv::Mat foreground() const;                // last foreground mask (processing size)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vigil::zones
