#include "vigil/hw/camera/camera_health.h"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "vigil/core/error.h"
#include "vigil/hw/device_error.h"

namespace vigil::hw {
namespace {

using std::chrono::milliseconds;

std::string secondsText(Clock::duration d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", std::chrono::duration<double>(d).count());
  return buf;
}

}  // namespace

const char* toString(CameraEvent::Kind kind) {
  return kind == CameraEvent::Kind::Offline ? "offline" : "online";
}

MonitoredCamera::MonitoredCamera(std::string name, std::unique_ptr<FrameSource> source,
                                 CameraOpener reopen, CameraHealthOptions options)
    : name_(std::move(name)), reopen_(std::move(reopen)), options_(options),
      source_(std::move(source)), backoff_(options.firstBackoff) {
  checkInput(!name_.empty(), "a monitored camera needs a name");
  checkInput(options_.minGap.count() > 0 && options_.gapFrames > 0 && options_.fpsWindow.count() > 0,
             "the camera health's gap and window must be positive");
  checkInput(options_.firstBackoff.count() > 0 && options_.maxBackoff >= options_.firstBackoff,
             "the camera health's back-off must be positive and grow");
  checkInput(options_.maxOutages >= 1, "the camera health must keep at least one outage");
  checkInput(source_ || reopen_, "a monitored camera needs a source or a way to open it");
  health_.camera = name_;
  if (source_) fps_ = source_->nominalFps();
  lastFrame_ = steadyStart_;  // before any frame, a gap counts from the start
}

double MonitoredCamera::nominalFps() const { return fps_; }

WallClock::time_point MonitoredCamera::wall(Clock::time_point t) const {
  return wallStart_ + std::chrono::duration_cast<WallClock::duration>(t - steadyStart_);
}

Clock::duration MonitoredCamera::gap() const {
  const auto frames = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.gapFrames / std::max(fps_, 0.1)));
  return std::max<Clock::duration>(options_.minGap, frames);
}

void MonitoredCamera::setEventListener(std::function<void(const CameraEvent&)> listener) {
  std::lock_guard<std::mutex> lock(mutex_);
  listener_ = std::move(listener);
}

void MonitoredCamera::emitAll(const std::vector<CameraEvent>& events) const {
  std::function<void(const CameraEvent&)> listener;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    listener = listener_;
  }
  if (listener)
    for (const CameraEvent& e : events) listener(e);
}

void MonitoredCamera::noteGap(Clock::time_point now, std::vector<CameraEvent>& events) const {
  if (health_.offlineSince || now - lastFrame_ <= gap()) return;
  // Never online yet: offline from the start; else from the last frame.
  const WallClock::time_point since = wall(lastFrame_);
  health_.online = false;
  health_.offlineSince = since;
  health_.outages.push_back({since, std::nullopt});
  if (static_cast<int>(health_.outages.size()) > options_.maxOutages) health_.outages.erase(health_.outages.begin());
  const std::string why = health_.lastError.empty() ? "no frame for " + secondsText(now - lastFrame_)
                                                    : health_.lastError;
  events.push_back({CameraEvent::Kind::Offline, name_, since, why});
}

std::optional<Frame> MonitoredCamera::grab(milliseconds timeout) {
  return guarded([&](FrameSource& source) { return source.grab(timeout); }, timeout);
}

std::optional<Frame> MonitoredCamera::grabExposedAfter(Clock::time_point notBefore, milliseconds timeout,
                                                       int* discarded) {
  // The source's own way of skipping stale frames (the simulated camera renders none).
  return guarded([&](FrameSource& source) { return source.grabExposedAfter(notBefore, timeout, discarded); },
                 timeout);
}

std::optional<Frame> MonitoredCamera::guarded(const std::function<std::optional<Frame>(FrameSource&)>& read,
                                              milliseconds timeout) {
  std::vector<CameraEvent> events;
  std::optional<Frame> frame;
  if (!source_) {
    const auto now = Clock::now();
    if (reopen_ && now >= nextReopen_) {
      try {
        source_ = reopen_();
        fps_ = source_->nominalFps();
        reopened_ = true;
        backoff_ = options_.firstBackoff;
      } catch (const DeviceError& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        health_.lastError = e.what();
        nextReopen_ = Clock::now() + backoff_;
        backoff_ = std::min(backoff_ * 2, options_.maxBackoff);
      }
    }
    if (!source_) {
      const auto wait = std::min<Clock::duration>(timeout, std::max<Clock::duration>(nextReopen_ - Clock::now(), milliseconds(1)));
      std::this_thread::sleep_for(wait);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        noteGap(Clock::now(), events);
      }
      emitAll(events);
      return std::nullopt;
    }
  }
  try {
    frame = read(*source_);
  } catch (const DeviceError& e) {
    source_.reset();
    std::lock_guard<std::mutex> lock(mutex_);
    health_.lastError = e.what();
    nextReopen_ = Clock::now();  // try at once; back-off from the next failure on
    if (!reopen_) health_.lastError += " (not reopened)";
  }
  const auto now = Clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    noteGap(now, events);
    if (frame) {
      if (health_.offlineSince) {
        health_.outages.back().end = wall(now);
        events.push_back({CameraEvent::Kind::Online, name_, wall(now),
                          "back after " + secondsText(wall(now) - *health_.offlineSince)});
        health_.offlineSince.reset();
      }
      if (reopened_) ++health_.reconnects, reopened_ = false, lastSequence_ = 0;
      health_.online = true;
      health_.lastError.clear();
      if (lastSequence_ != 0 && frame->sequence > lastSequence_ + 1)
        health_.dropped += frame->sequence - lastSequence_ - 1;
      lastSequence_ = frame->sequence;
      ++health_.frames;
      lastFrame_ = now;
      recent_.push_back(now);
      while (now - recent_.front() > options_.fpsWindow) recent_.pop_front();
    }
  }
  emitAll(events);
  return frame;
}

CameraHealth MonitoredCamera::health() const {
  std::vector<CameraEvent> events;
  CameraHealth out;
  const auto now = Clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    noteGap(now, events);
    while (!recent_.empty() && now - recent_.front() > options_.fpsWindow) recent_.pop_front();
    out = health_;
    // Frame intervals over the window; none while out (the window empties).
    if (recent_.size() >= 2 && health_.online)
      out.fps = (recent_.size() - 1) / std::chrono::duration<double>(recent_.back() - recent_.front()).count();
    if (health_.frames > 0) out.lastFrameAgeMs = std::chrono::duration<double, std::milli>(now - lastFrame_).count();
  }
  emitAll(events);
  return out;
}

}  // namespace vigil::hw
