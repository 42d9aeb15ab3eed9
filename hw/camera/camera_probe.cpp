#include "vigil/hw/camera/camera_probe.h"

#include <algorithm>
#include <ctime>
#include <thread>

#include "vigil/core/error.h"
#include "vigil/hw/device_error.h"

namespace vigil::hw {
namespace {

using std::chrono::duration_cast;
using std::chrono::milliseconds;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

CameraProbe::CameraProbe(CameraProbeOptions options) : options_(std::move(options)) {
  checkInput(options_.duration.count() > 0, "the probe's duration must be positive");
  checkInput(options_.minGap.count() > 0 && options_.gapFrames > 0, "the outage gap must be positive");
  checkInput(options_.poll.count() > 0, "the probe's poll interval must be positive");
  if (!options_.sleep) options_.sleep = [](milliseconds d) { std::this_thread::sleep_for(d); };
}

Clock::duration CameraProbe::outageGap(double fps) const {
  const Clock::duration frames = (fps > 0.0)
      ? duration_cast<Clock::duration>(std::chrono::duration<double>(options_.gapFrames / fps))
      : Clock::duration::zero();
  return std::max<Clock::duration>(options_.minGap, frames);
}

CameraProbeResult CameraProbe::run(std::unique_ptr<FrameSource> source, const SourceReopener& reopen) {
  checkInput(source != nullptr, "no source to probe");
  CameraProbeResult result;
  result.source = source->name();
  const Clock::time_point start = options_.now();
  const auto wallStart = std::chrono::system_clock::now();
  const auto wall = [&](Clock::time_point t) {
    return wallStart + duration_cast<std::chrono::system_clock::duration>(t - start);
  };
  const Clock::time_point deadline = start + options_.duration;
  Clock::time_point last = start;  // before any frame, a gap counts from the start
  Clock::duration upTime{};        // between frames, outages left out
  std::uint64_t upIntervals = 0;
  bool out = false;
  double fps = source->nominalFps();  // kept while the source is lost
  const auto noteGap = [&](Clock::time_point now) {
    if (source) fps = source->nominalFps();
    if (!out && now - last > outageGap(fps)) {
      result.outages.push_back({wall(last), std::nullopt});
      out = true;
    }
  };

  for (Clock::time_point now = start; now < deadline; now = options_.now()) {
    if (!source) {  // failed earlier: try to get it back, the outage goes on meanwhile
      try {
        source = reopen(std::chrono::ceil<milliseconds>(deadline - options_.now()));
        ++result.reopened;
      } catch (const DeviceError&) {
        const auto left = duration_cast<milliseconds>(deadline - options_.now());
        options_.sleep(std::clamp(left, milliseconds(0), options_.reopenBackoff));
      }
      noteGap(options_.now());
      continue;
    }
    const auto left = std::chrono::ceil<milliseconds>(deadline - now);
    std::optional<Frame> frame;
    try {
      frame = source->grab(std::min(options_.poll, left));
    } catch (const DeviceError& e) {
      if (!reopen) {
        result.ended = e.what();
        break;
      }
      source.reset();
    }
    now = options_.now();
    noteGap(now);  // also when a frame came after a read that blocked through the whole gap
    if (!frame) continue;
    if (out) {
      result.outages.back().end = wall(now);
      out = false;
    } else if (result.frames > 0) {
      upTime += now - last;
      ++upIntervals;
    }
    ++result.frames;
    last = now;
    result.width = frame->image.cols;
    result.height = frame->image.rows;
  }
  if (!out && result.ended.empty()) noteGap(std::min(options_.now(), deadline));
  result.seconds = secondsBetween(start, std::min(options_.now(), deadline));
  if (upIntervals > 0 && upTime > Clock::duration::zero())
    result.fps = upIntervals / std::chrono::duration<double>(upTime).count();
  return result;
}

std::string toIso8601Utc(std::chrono::system_clock::time_point t) {
  const auto ms = duration_cast<milliseconds>(t.time_since_epoch()).count();
  const std::time_t secs = static_cast<std::time_t>(ms >= 0 ? ms / 1000 : (ms - 999) / 1000);
  const long long frac = ms - static_cast<long long>(secs) * 1000;
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[80];
  std::snprintf(out, sizeof out, "%s.%03lldZ", buf, frac);
  return out;
}

}  // namespace vigil::hw
