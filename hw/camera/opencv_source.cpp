#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <algorithm>
#include <cctype>
#include <thread>

#include "vigil/hw/camera_sources.h"
#include "vigil/hw/device_error.h"

namespace vigil::hw {
namespace {

bool isIndex(const std::string& s) {
  return !s.empty() && s.size() < 4 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

bool isStream(const std::string& s) {
  return s.rfind("rtsp://", 0) == 0 || s.rfind("http://", 0) == 0 || s.rfind("https://", 0) == 0;
}

class OpenCvSource : public FrameSource {
 public:
  explicit OpenCvSource(const OpenCvSourceOptions& o) : options_(o) { open(); }

  std::string name() const override { return options_.spec; }
  double nominalFps() const override { return fps_; }

  std::optional<Frame> grab(std::chrono::milliseconds timeout) override {
    const auto deadline = Clock::now() + timeout;
    const bool file = !isStream(options_.spec) && !isIndex(options_.spec);
    if (file && options_.realTime && sequence_ > 0) {
      if (nextDue_ > deadline) {
        std::this_thread::sleep_until(deadline);
        return std::nullopt;
      }
      std::this_thread::sleep_until(nextDue_);
    }
    while (true) {
      if (!capture_.isOpened()) reconnect(deadline);
      cv::Mat image;
      const auto exposure = Clock::now();
      if (capture_.read(image) && !image.empty()) {
        Frame f;
        if (image.type() == CV_8UC1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
        if (image.type() == CV_8UC4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
        f.image = image;
        f.exposure = exposure;
        f.sequence = ++sequence_;
        // On the file's own clock (no drift), unless decoding fell far behind it.
        const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / fps_));
        nextDue_ = (sequence_ == 1 || exposure - nextDue_ > 10 * period ? exposure : nextDue_) + period;
        return f;
      }
      if (file)
        throw DeviceError("video file " + options_.spec + " ended after " + std::to_string(sequence_) + " frames");
      capture_.release();
      if (Clock::now() >= deadline) return std::nullopt;
    }
  }

 private:
  void open() {
    const int ms = static_cast<int>(options_.openTimeout.count());
    const std::vector<int> params = {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, ms, cv::CAP_PROP_READ_TIMEOUT_MSEC, ms};
    bool ok = false;
    try {
      // Files and streams through FFmpeg, the backend that honours the open and read
      // time-outs (GStreamer's, when its plugins are installed, would wait far longer for a
      // stream that never answers).
      ok = isIndex(options_.spec) ? capture_.open(std::stoi(options_.spec), cv::CAP_ANY, params)
                                  : capture_.open(options_.spec, cv::CAP_FFMPEG, params);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (!ok || !capture_.isOpened()) {
      if (isIndex(options_.spec))
        throw DeviceError("camera " + options_.spec + " does not exist or cannot be opened");
      if (isStream(options_.spec))
        throw DeviceError("stream " + options_.spec + " did not answer within " + std::to_string(ms) + " ms");
      throw DeviceError("cannot open video file " + options_.spec);
    }
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    fps_ = (fps > 0 && fps < 1000) ? fps : 25.0;
  }

  // Streams and cameras that drop: reopen with exponential back-off, up to maxReconnects.
  void reconnect(Clock::time_point deadline) {
    auto wait = std::chrono::milliseconds(200);
    for (int attempt = 1; attempt <= options_.maxReconnects; ++attempt) {
      try {
        open();
        return;
      } catch (const DeviceError&) {
        if (Clock::now() + wait > deadline) break;
        std::this_thread::sleep_for(wait);
        wait = std::min(wait * 2, std::chrono::milliseconds(5000));
      }
    }
    throw DeviceError(options_.spec + " was lost and did not come back");
  }

  OpenCvSourceOptions options_;
  cv::VideoCapture capture_;
  double fps_ = 25.0;
  std::uint64_t sequence_ = 0;
  Clock::time_point nextDue_{};  // realTime files: when the next frame is due
};

}  // namespace

std::unique_ptr<FrameSource> openOpenCvSource(const OpenCvSourceOptions& options) {
  return std::make_unique<OpenCvSource>(options);
}

}  // namespace vigil::hw
