#include "vigil/zones/occupancy.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>

#include "vigil/core/error.h"

namespace vigil::zones {
namespace {

// One person and zone: consecutive frames seen inside / not inside, and the confirmed state.
struct ZoneState {
  int in = 0, out = 0;
  bool inside = false;
};

struct Track {
  int id = 0;
  cv::Point2d foot;  // frame pixels
  cv::Rect box;
  int missed = 0;    // frames since last seen
  std::vector<ZoneState> zones;
};

struct Blob {
  cv::Rect box;  // frame pixels
  cv::Point2d foot;
};

// A person whose clothes match the background in places falls apart into pieces (head,
// trunk, legs); a trunk's bottom would be taken for a foot. Two boxes are one person when
// they are less than a fifth of the taller one apart sideways and a third of it
// vertically, and together still person-shaped (at most 0.6 as wide as tall), so two people
// side by side stay two.
std::vector<cv::Rect> mergePieces(std::vector<cv::Rect> boxes) {
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < boxes.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < boxes.size() && !merged; ++j) {
        const cv::Rect a = boxes[i], b = boxes[j], u = a | b;
        const int h = std::max(a.height, b.height);
        const int gapX = std::max(a.x, b.x) - std::min(a.x + a.width, b.x + b.width);
        const int gapY = std::max(a.y, b.y) - std::min(a.y + a.height, b.y + b.height);
        if (gapX * 5 <= h && gapY * 3 <= h && u.width * 5 <= u.height * 3) {
          boxes[i] = u;
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
      }
  }
  return boxes;
}

}  // namespace

const char* toString(ZoneEvent::Kind kind) { return kind == ZoneEvent::Kind::Enter ? "enter" : "leave"; }

void OccupancyOptions::check() const {
  checkInput(warmupFrames >= 1 && warmupFrames <= 100000, "warm-up must be 1..100000 frames");
  checkInput(history >= 2 && history <= 100000, "background history must be 2..100000 frames");
  checkInput(std::isfinite(varThreshold) && varThreshold > 0.0, "the foreground threshold must be > 0");
  checkInput(processingWidth >= 32 && processingWidth <= 8192, "processing width must be 32..8192 pixels");
  checkInput(std::isfinite(minBlobFraction) && minBlobFraction > 0.0 && minBlobFraction < 0.5,
             "the smallest blob must be a fraction of the image in (0, 0.5)");
  checkInput(enterFrames >= 1 && enterFrames <= 1000, "enter frames must be 1..1000");
  checkInput(leaveFrames >= 1 && leaveFrames <= 1000, "leave frames must be 1..1000");
  checkInput(std::isfinite(gate) && gate > 0.0 && gate <= 10.0, "the tracking gate must lie in (0, 10] blob heights");
}

struct OccupancyMonitor::Impl {
  CameraZones original, zones;
  OccupancyOptions options;
  cv::Ptr<cv::BackgroundSubtractorMOG2> mog;
  cv::Size frameSize, workSize;
  double scale = 1.0;  // frame pixels per processing pixel
  long frameCount = 0;
  std::vector<cv::Mat> masks;  // frame size
  bool masksReady = false;
  cv::Mat fg;
  std::vector<Track> tracks;
  std::vector<Person> people;
  int nextTrack = 1;

  void start(const cv::Mat& frame) {
    frameSize = frame.size();
    zones = original.scaledTo(frameSize);
    scale = std::max(1.0, static_cast<double>(frameSize.width) / options.processingWidth);
    workSize = {std::max(1, static_cast<int>(std::lround(frameSize.width / scale))),
                std::max(1, static_cast<int>(std::lround(frameSize.height / scale)))};
    mog = cv::createBackgroundSubtractorMOG2(options.history, options.varThreshold, true);
    masks.assign(zones.zones.size(), cv::Mat());
    for (std::size_t i = 0; i < zones.zones.size(); ++i)
      if (zones.zones[i].kind == ZoneKind::Polygon) masks[i] = vigil::zones::zoneMask(zones.zones[i], frameSize);
  }

  void buildClusterMasks() {
    cv::Mat background;
    mog->getBackgroundImage(background);
    if (background.channels() == 1) cv::cvtColor(background, background, cv::COLOR_GRAY2BGR);
    if (background.size() != frameSize) cv::resize(background, background, frameSize, 0, 0, cv::INTER_LINEAR);
    for (std::size_t i = 0; i < zones.zones.size(); ++i)
      if (zones.zones[i].kind == ZoneKind::ColourCluster) masks[i] = vigil::zones::zoneMask(zones.zones[i], frameSize, background);
    masksReady = true;
  }

  std::vector<Blob> blobs() const {
    cv::Mat m = fg == 255;  // 127 = shadow
    const int k = std::max(3, (workSize.width / 160) | 1);
    cv::morphologyEx(m, m, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    // Join a person's parts (head, trunk, legs) that the background splits.
    cv::morphologyEx(m, m, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {k, 2 * k + 1}));
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(m, labels, stats, centroids, 8, CV_32S);
    const double minArea = options.minBlobFraction * workSize.area();
    std::vector<cv::Rect> parts;
    for (int i = 1; i < n; ++i)
      if (stats.at<int>(i, cv::CC_STAT_AREA) >= minArea / 4)
        parts.emplace_back(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                           stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    parts = mergePieces(parts);
    std::vector<Blob> out;
    for (const cv::Rect& r : parts) {
      if (r.area() < minArea) continue;
      Blob b;
      b.box = cv::Rect(static_cast<int>(std::floor(r.x * scale)), static_cast<int>(std::floor(r.y * scale)),
                       static_cast<int>(std::ceil(r.width * scale)), static_cast<int>(std::ceil(r.height * scale))) &
              cv::Rect({0, 0}, frameSize);
      b.foot = {(r.x + 0.5 * r.width) * scale, (r.y + r.height) * scale - 0.5};
      out.push_back(b);
    }
    return out;
  }

  std::vector<int> zonesAt(cv::Point2d foot) const {
    std::vector<int> in;
    const int x = std::clamp(static_cast<int>(std::floor(foot.x)), 0, frameSize.width - 1);
    const int y = std::clamp(static_cast<int>(std::floor(foot.y)), 0, frameSize.height - 1);
    for (std::size_t i = 0; i < masks.size(); ++i)
      if (!masks[i].empty() && masks[i].at<std::uint8_t>(y, x)) in.push_back(static_cast<int>(i));
    return in;
  }

  ZoneEvent event(ZoneEvent::Kind kind, const Track& t, int zone, double time, const cv::Mat& frame) const {
    ZoneEvent e;
    e.kind = kind;
    e.zone = zones.zones[static_cast<std::size_t>(zone)].name;
    e.zoneIndex = zone;
    e.camera = zones.camera;
    e.track = t.id;
    e.frame = frameCount - 1;
    e.time = time;
    e.foot = t.foot;
    e.box = t.box;
    if (kind == ZoneEvent::Kind::Enter && options.snapshots && !frame.empty()) e.snapshot = frame.clone();
    return e;
  }

  // Matches blobs to tracks greedily, nearest feet first, within the gate.
  void associate(const std::vector<Blob>& found, std::vector<int>& blobTrack) {
    struct Pair { double d; int t, b; };
    std::vector<Pair> pairs;
    for (std::size_t t = 0; t < tracks.size(); ++t)
      for (std::size_t b = 0; b < found.size(); ++b) {
        const double height = std::max(tracks[t].box.height, found[b].box.height);
        const double d = cv::norm(tracks[t].foot - found[b].foot);
        if (d <= std::max(8.0, options.gate * height)) pairs.push_back({d, int(t), int(b)});
      }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    std::vector<bool> trackUsed(tracks.size(), false);
    blobTrack.assign(found.size(), -1);
    for (const Pair& p : pairs) {
      if (trackUsed[static_cast<std::size_t>(p.t)] || blobTrack[static_cast<std::size_t>(p.b)] >= 0) continue;
      trackUsed[static_cast<std::size_t>(p.t)] = true;
      blobTrack[static_cast<std::size_t>(p.b)] = p.t;
    }
  }

  void step(const cv::Mat& frame, double time, std::vector<ZoneEvent>& events) {
    const std::vector<Blob> found = blobs();
    std::vector<int> blobTrack;
    associate(found, blobTrack);
    const std::size_t zoneCount = zones.zones.size();
    std::vector<bool> seen(tracks.size(), false);
    for (std::size_t b = 0; b < found.size(); ++b) {
      int t = blobTrack[b];
      if (t < 0) {
        Track fresh;
        fresh.id = nextTrack++;
        fresh.zones.assign(zoneCount, ZoneState());
        tracks.push_back(fresh);
        seen.push_back(false);
        t = static_cast<int>(tracks.size()) - 1;
      }
      Track& tr = tracks[static_cast<std::size_t>(t)];
      seen[static_cast<std::size_t>(t)] = true;
      tr.foot = found[b].foot;
      tr.box = found[b].box;
      tr.missed = 0;
      const std::vector<int> in = zonesAt(tr.foot);
      for (std::size_t z = 0; z < zoneCount; ++z) {
        ZoneState& s = tr.zones[z];
        if (std::find(in.begin(), in.end(), static_cast<int>(z)) != in.end()) {
          s.in += 1, s.out = 0;
          if (!s.inside && s.in >= options.enterFrames) {
            s.inside = true;
            events.push_back(event(ZoneEvent::Kind::Enter, tr, static_cast<int>(z), time, frame));
          }
        } else {
          s.out += 1, s.in = 0;
          if (s.inside && s.out >= options.leaveFrames) {
            s.inside = false;
            events.push_back(event(ZoneEvent::Kind::Leave, tr, static_cast<int>(z), time, frame));
          }
        }
      }
    }
    // Unseen tracks: count towards leaving; drop them once they would have left.
    std::vector<Track> kept;
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      Track& tr = tracks[t];
      if (!seen[t]) {
        tr.missed += 1;
        for (std::size_t z = 0; z < zoneCount; ++z) {
          ZoneState& s = tr.zones[z];
          s.in = 0, s.out += 1;
          if (s.inside && s.out >= options.leaveFrames) {
            s.inside = false;
            events.push_back(event(ZoneEvent::Kind::Leave, tr, static_cast<int>(z), time, frame));
          }
        }
      }
      if (tr.missed < options.leaveFrames) kept.push_back(tr);
    }
    tracks.swap(kept);
    people.clear();
    for (const Track& tr : tracks) {
      if (tr.missed > 0) continue;
      Person p{tr.id, tr.box, tr.foot, {}};
      for (std::size_t z = 0; z < zoneCount; ++z)
        if (tr.zones[z].inside) p.zones.push_back(static_cast<int>(z));
      people.push_back(p);
    }
  }
};

OccupancyMonitor::OccupancyMonitor(CameraZones zones, const OccupancyOptions& options)
    : impl_(std::make_unique<Impl>()) {
  zones.check();
  options.check();
  impl_->original = std::move(zones);
  impl_->options = options;
}

OccupancyMonitor::~OccupancyMonitor() = default;

std::vector<ZoneEvent> OccupancyMonitor::process(const cv::Mat& frame, double time) {
  Impl& m = *impl_;
  checkInput(!frame.empty(), "empty frame");
  checkInput(frame.depth() == CV_8U && (frame.channels() == 3 || frame.channels() == 1),
             "zone monitoring needs 8-bit colour or grey frames");
  checkInput(std::isfinite(time), "frame time must be finite");
  if (m.frameCount == 0) m.start(frame);
  checkInput(frame.size() == m.frameSize,
             "the stream changed size from " + sizeToString(m.frameSize.width, m.frameSize.height) + " to " +
                 sizeToString(frame.cols, frame.rows));
  cv::Mat bgr = frame;
  if (frame.channels() == 1) cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
  cv::Mat work = bgr;
  if (m.workSize != m.frameSize) cv::resize(bgr, work, m.workSize, 0, 0, cv::INTER_AREA);
  ++m.frameCount;
  // Learn fast while warming up (MOG2's own 1/n rate), then at the history's rate.
  m.mog->apply(work, m.fg, m.frameCount <= m.options.warmupFrames ? -1.0 : 1.0 / m.options.history);
  std::vector<ZoneEvent> events;
  if (m.frameCount < m.options.warmupFrames) return events;
  if (!m.masksReady) {
    m.buildClusterMasks();
    return events;
  }
  m.step(bgr, time, events);
  return events;
}

std::vector<ZoneEvent> OccupancyMonitor::close(double time) {
  Impl& m = *impl_;
  std::vector<ZoneEvent> events;
  for (Track& tr : m.tracks)
    for (std::size_t z = 0; z < tr.zones.size(); ++z)
      if (tr.zones[z].inside) {
        tr.zones[z].inside = false;
        events.push_back(m.event(ZoneEvent::Kind::Leave, tr, static_cast<int>(z), time, cv::Mat()));
      }
  return events;
}

bool OccupancyMonitor::ready() const { return impl_->masksReady; }
long OccupancyMonitor::frames() const { return impl_->frameCount; }
const std::vector<Person>& OccupancyMonitor::people() const { return impl_->people; }
const CameraZones& OccupancyMonitor::zones() const {
  return impl_->frameCount > 0 ? impl_->zones : impl_->original;
}
cv::Mat OccupancyMonitor::zoneMask(int zone) const {
  if (zone < 0 || zone >= static_cast<int>(impl_->masks.size())) return cv::Mat();
  return impl_->masks[static_cast<std::size_t>(zone)];
}
cv::Mat OccupancyMonitor::foreground() const { return impl_->fg; }

}  // namespace vigil::zones
