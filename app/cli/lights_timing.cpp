#include "lights_timing.h"

#include <opencv2/imgproc.hpp>

#include "command.h"
#include "quiet_stderr.h"
#include "vigil/core/error.h"
#include "vigil/core/output_folder.h"
#include "vigil/hw/capture/emergency_off.h"
#include "vigil/hw/capture/light_watchdog.h"
#include "vigil/hw/capture/timing_calibration.h"

namespace vigil::cli {
namespace {

int captureFailed(const hw::CaptureError& e, const char* what) {
  std::cerr << "vigil-cli: " << what << " failed (" << hw::toString(e.kind()) << "): " << e.what()
            << "; all lights are off" << std::endl;
  return 1;
}

// Ambient and each light frame side by side, the region outlined (the technician's look).
cv::Mat sideBySide(const hw::CaptureResult& r, const cv::Rect& region) {
  std::vector<cv::Mat> tiles{r.ambient.clone()};
  for (const cv::Mat& m : r.lit) tiles.push_back(m.clone());
  for (cv::Mat& t : tiles)
    if (!region.empty()) cv::rectangle(t, region, cv::Scalar(0, 255, 255), 2);
  cv::Mat out;
  cv::hconcat(tiles, out);
  return out;
}

}  // namespace

void defineTiming(CLI::App& app, TimingArgs& a) {
  addRigOptions(app, a.rig);
  addCheckOptions(app, a.rig, "Least rise over dark in --roi, grey levels, for a light to be seen at all (default 3)");
  app.add_option("--repeats", a.repeats, "On/off switches per light, 1..50 (default 3)");
  app.add_option("--max-delay", a.maxDelayMs, "Longest a switch may take to show, ms, 50..20000 (default 2000)");
  app.add_option("--margin", a.marginFrames, "Settle margin past the last stale frame, frame periods (default 0.5)");
  app.add_flag("--json", a.json, "Print JSON");
}

void defineTest(CLI::App& app, TestArgs& a) {
  addRigOptions(app, a.rig);
  addCheckOptions(app, a.rig, "Unused by the test (it measures the rises); accepted for symmetry with capture");
  app.add_option("--settle", a.settleMs, "Settle time after each switch, ms (default 100)");
  app.add_option("--timeout", a.timeoutMs, "Longest wait for a fresh frame, ms (default 2000)");
  app.add_option("--out", a.out, "Also save ambient.png, light1.png ... and side-by-side.png here");
  app.add_flag("--json", a.json, "Print JSON");
}

int runTiming(const TimingArgs& a) {
  hw::TimingOptions o;
  o.lights = a.rig.lights;
  o.repeats = a.repeats;
  o.maxDelay = std::chrono::milliseconds(a.maxDelayMs);
  o.marginFrames = a.marginFrames;
  o.region = checkRegion(a.rig);
  o.minRise = a.rig.minRise;
  CliRig rig = openCliRig(a.rig);
  o.check(*rig.lights);
  hw::LightWatchdog watchdog(*rig.lights, std::chrono::milliseconds(a.maxDelayMs) * 2 + std::chrono::seconds(1));
  hw::EmergencyOffGuard guard(watchdog);
  hw::TimingCalibration t;
  try {
    QuietStderr quiet;
    t = hw::calibrateTiming(*rig.camera, watchdog, o);
  } catch (const hw::CaptureError& e) {
    return captureFailed(e, "timing calibration");
  }
  nlohmann::json lights = nlohmann::json::array();
  for (const auto& l : t.lights)
    lights.push_back({{"light", l.light}, {"rise", l.rise}, {"frames_to_show", l.framesToShow},
                      {"frames_to_hide", l.framesToHide}, {"ms_to_show", l.msToShow}});
  const nlohmann::json out = {{"source", rig.camera->name()}, {"lights", lights},
                              {"delay_frames", t.delayFrames}, {"consistent", t.consistent},
                              {"frame_period_ms", t.framePeriodMs}, {"stale_ms", t.staleMs},
                              {"settle_ms", t.settle.count()}, {"seconds", t.seconds}};
  if (a.json) {
    printJson(out);
  } else {
    std::cout << rig.camera->name() << ": frames arrive " << t.delayFrames << " frame(s) late"
              << (t.consistent ? "" : " at worst (not every switch agreed)") << "; settle time "
              << t.settle.count() << " ms (frame period " << t.framePeriodMs << " ms)" << std::endl;
  }
  return 0;
}

int runTest(const TestArgs& a) {
  hw::CaptureOptions o;
  o.lights = a.rig.lights;
  o.settle = std::chrono::milliseconds(a.settleMs);
  o.frameTimeout = std::chrono::milliseconds(a.timeoutMs);
  o.region = checkRegion(a.rig);
  CliRig rig = openCliRig(a.rig);
  hw::LightWatchdog watchdog(*rig.lights);
  hw::EmergencyOffGuard guard(watchdog);
  hw::TestSequenceResult r;
  try {
    QuietStderr quiet;
    r = hw::runTestSequence(*rig.camera, watchdog, o);
  } catch (const hw::CaptureError& e) {
    return captureFailed(e, "test sequence");
  }
  if (!a.out.empty()) {
    OutputFolder folder(a.out);
    folder.writeImage("ambient.png", r.capture.ambient);
    for (size_t k = 0; k < r.capture.lit.size(); ++k)
      folder.writeImage("light" + std::to_string(k + 1) + ".png", r.capture.lit[k]);
    folder.writeImage("side-by-side.png", sideBySide(r.capture, o.region));
    folder.commit();
  }
  const nlohmann::json out = {{"source", rig.camera->name()}, {"settle_ms", a.settleMs},
                              {"rises", r.capture.rises}, {"weakest_rise", r.weakestRise},
                              {"suggested_min_rise", r.suggestedMinRise},
                              {"problem", r.problem.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.problem)}};
  if (a.json) {
    printJson(out);
  } else {
    for (size_t k = 0; k < r.capture.rises.size(); ++k)
      std::cout << "light " << k + 1 << ": " << r.capture.rises[k] << " grey levels over ambient" << std::endl;
    std::cout << "suggested --min-rise " << r.suggestedMinRise << std::endl;
    if (!r.problem.empty()) std::cout << "problem: " << r.problem << std::endl;
  }
  return 0;
}

}  // namespace vigil::cli
