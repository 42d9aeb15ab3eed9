#include "vigil/hw/sim/sim_station.h"

#include <cmath>
#include <thread>

#include "vigil/core/error.h"
#include "vigil/hw/sim/kinect_model.h"
#include "vigil/hw/sim/render_set.h"

namespace vigil::hw {
namespace {

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

sim::SimScene buildWorld(const SimStationOptions& options) {
  sim::SimScene world = sim::buildScene(options.scene);
  if (options.depthMount) sim::mountForDepth(world);
  return world;
}

}  // namespace

SimStation::SimStation(const SimStationOptions& options)
    : options_(options),
      clock_(options.clock ? options.clock : std::make_shared<const SteadySimClock>()),
      world_(buildWorld(options)) {
  checkInput(options.fps > 0.0 && options.fps <= 120.0, "frame rate must lie in (0, 120] fps");
  checkInput(!options.cameraName.empty(), "the simulated camera needs a name");
  checkInput(options.deliveryDelayFrames >= 0 && options.deliveryDelayFrames <= 60,
             "the simulated delivery delay must lie in 0..60 frames");
  checkInput(options.streamBuffer >= 0 && options.streamBuffer <= 600,
             "the simulated stream buffer must lie in 0..600 frames");
  staticBuffers_ = sim::renderGeometry(world_.scene, world_.camera, world_.rig);
  history_.push_back({Clock::now() - std::chrono::hours(1),
                      std::vector<bool>(world_.rig.lights.size(), false)});
  // Warm up (noise table, frame buffers) so that the first frame is as quick as the others;
  // the frame clock starts after it.
  start_ = Clock::now();
  render(start_, 0);
  start_ = Clock::now();
}

void SimStation::setLight(int index0, bool on) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<bool> states = history_.back().states;
  checkInput(index0 >= 0 && index0 < static_cast<int>(states.size()),
             "the simulated rig has lights 1.." + std::to_string(states.size()) + ", not " +
                 std::to_string(index0 + 1));
  states[index0] = on;
  history_.push_back({Clock::now(), states});
  // Keep a bounded history: nothing needs light states older than a minute.
  const auto horizon = Clock::now() - std::chrono::minutes(1);
  while (history_.size() > 2 && history_[1].when < horizon) history_.erase(history_.begin());
}

std::vector<bool> SimStation::lightsAt(Clock::time_point t) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = history_.rbegin(); it != history_.rend(); ++it)
    if (it->when <= t) return it->states;
  return history_.front().states;
}

std::vector<bool> SimStation::lightsNow() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_.back().states;
}

double SimStation::worldSeconds(Clock::time_point t) const { return clock_->worldSeconds(t, start_); }

sim::GeometryBuffers SimStation::buffersAt(Clock::time_point t) const {
  const double s = worldSeconds(t);
  const sim::Scene walkers = sim::buildWalkers(options_.scene, s, nullptr);
  if (walkers.size() == 0) return staticBuffers_;
  return sim::renderWithDynamic(world_.scene, staticBuffers_, walkers, world_.camera, world_.rig);
}

cv::Mat SimStation::render(Clock::time_point t, std::uint64_t noiseSeed,
                           std::vector<bool>* lightsUsed) const {
  const double s = worldSeconds(t);
  const sim::Scene walkers = sim::buildWalkers(options_.scene, s, nullptr);
  const std::vector<bool> lights = lightsAt(t);
  if (lightsUsed) *lightsUsed = lights;
  if (walkers.size() == 0)
    return sim::composeFrame(staticBuffers_, world_.rig, lights, world_.sensor, noiseSeed);
  std::lock_guard<std::mutex> lock(workMutex_);
  sim::renderWithDynamic(world_.scene, staticBuffers_, walkers, world_.camera, world_.rig, work_);
  return sim::composeFrame(work_, world_.rig, lights, world_.sensor, noiseSeed);
}

std::uint64_t SimStation::frameSeed(std::uint64_t slot) const {
  return sim::frameNoiseSeed(options_.scene.seed, static_cast<int>(slot % 1000000) + 16);
}

SimCamera::SimCamera(std::shared_ptr<SimStation> station) : station_(std::move(station)) {}

std::string SimCamera::name() const { return station_->options().cameraName; }

double SimCamera::nominalFps() const { return station_->options().fps; }

bool SimCamera::ideal() const {
  return station_->options().deliveryDelayFrames == 0 && station_->options().streamBuffer == 0;
}

Clock::time_point SimCamera::exposureOf(std::uint64_t slot) const {
  const double period = 1.0 / station_->options().fps;
  return station_->start() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(slot * period));
}

std::uint64_t SimCamera::firstReadable(Clock::time_point t) const {
  // The newest slot that has arrived by t (its exposure began delay slots earlier).
  const double period = 1.0 / station_->options().fps;
  const double elapsed = seconds(t - station_->start());
  const double newest = std::floor(elapsed / period) - station_->options().deliveryDelayFrames;
  const auto buffer = static_cast<double>(station_->options().streamBuffer);
  // No queue: the newest frame (a driver's ring buffer drops the ones a late reader missed);
  // a queue: the oldest it still holds.
  const double oldest = buffer > 0 ? newest - buffer + 1 : newest;
  return static_cast<std::uint64_t>(std::max(0.0, oldest));
}

std::optional<Frame> SimCamera::grab(std::chrono::milliseconds timeout) {
  return deliver(std::max(lastIndex_ + 1, firstReadable(Clock::now())), timeout);
}

std::optional<Frame> SimCamera::grabExposedAfter(Clock::time_point notBefore,
                                                 std::chrono::milliseconds timeout,
                                                 int* discarded) {
  const double period = 1.0 / station_->options().fps;
  std::uint64_t slot;
  if (ideal()) {
    const double from = seconds(notBefore - station_->start());
    const auto first = static_cast<std::uint64_t>(std::max(0.0, std::ceil(from / period - 1e-9)));
    slot = std::max(lastIndex_ + 1, first);
  } else {
    // Stamped when handed over: queued frames read before notBefore are stale, and so is
    // every frame arriving before it. Skipped without rendering them (they would be
    // discarded anyway).
    const Clock::time_point now = Clock::now();
    slot = std::max(lastIndex_ + 1, firstReadable(now));
    if (now < notBefore) {
      const double from = seconds(notBefore - station_->start());
      const double arrival = std::ceil(from / period - 1e-9) - station_->options().deliveryDelayFrames;
      slot = std::max<std::uint64_t>(slot, static_cast<std::uint64_t>(std::max(0.0, arrival)));
    }
  }
  if (discarded && slot > lastIndex_ + 1 && lastIndex_ > 0)
    *discarded += static_cast<int>(std::min<std::uint64_t>(slot - lastIndex_ - 1, 1000));
  return deliver(slot, timeout);
}

std::optional<Frame> SimCamera::deliver(std::uint64_t slot, std::chrono::milliseconds timeout) {
  const auto exposure = exposureOf(slot);
  const auto arrival = exposureOf(slot + static_cast<std::uint64_t>(station_->options().deliveryDelayFrames));
  if (arrival > Clock::now() + timeout) {
    std::this_thread::sleep_for(timeout);
    return std::nullopt;
  }
  // Render while waiting for the exposure (people's positions at that time are known), with
  // the lights as they are now; if a switch lands before the exposure, render again.
  const std::uint64_t seed = station_->frameSeed(slot);
  std::vector<bool> used;
  cv::Mat image = station_->render(exposure, seed, &used);
  std::this_thread::sleep_until(arrival);
  if (station_->lightsAt(exposure) != used) image = station_->render(exposure, seed);
  Frame frame;
  frame.exposure = ideal() ? exposure : std::max(arrival, Clock::now());
  frame.image = image;
  frame.sequence = ++sequence_;
  lastIndex_ = slot;
  return frame;
}

SimLights::SimLights(std::shared_ptr<SimStation> station) : station_(std::move(station)) {}

int SimLights::lightCount() const { return static_cast<int>(station_->world().rig.lights.size()); }

void SimLights::set(int light, bool on) {
  checkInput(light >= 1 && light <= lightCount(),
             "light " + std::to_string(light) + " does not exist (the simulated rig has " +
                 std::to_string(lightCount()) + ")");
  station_->setLight(light - 1, on);
}

void SimLights::allOff() noexcept {
  try {
    for (int k = 1; k <= lightCount(); ++k) station_->setLight(k - 1, false);
  } catch (...) {
  }
}

std::vector<bool> SimLights::states() const { return station_->lightsNow(); }

}  // namespace vigil::hw
