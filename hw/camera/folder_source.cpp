#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <filesystem>
#include <thread>

#include "vigil/core/error.h"
#include "vigil/hw/camera_sources.h"
#include "vigil/hw/device_error.h"

namespace vigil::hw {
namespace {

class FolderSource : public FrameSource {
 public:
  FolderSource(std::vector<std::string> files, std::string folder, double fps, bool loop)
      : files_(std::move(files)), folder_(std::move(folder)), fps_(fps), loop_(loop) {}

  std::string name() const override { return folder_; }
  double nominalFps() const override { return fps_; }

  std::optional<Frame> grab(std::chrono::milliseconds timeout) override {
    if (next_ >= files_.size()) {
      if (!loop_) throw DeviceError("image folder " + folder_ + " has no more images");
      next_ = 0;
    }
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / fps_));
    const auto due = last_ + period;
    if (due > Clock::now() + timeout) {
      std::this_thread::sleep_for(timeout);
      return std::nullopt;
    }
    std::this_thread::sleep_until(due);
    cv::Mat image = cv::imread(files_[next_], cv::IMREAD_COLOR);
    if (image.empty()) throw DeviceError("cannot read image " + files_[next_]);
    ++next_;
    last_ = Clock::now();
    Frame f;
    f.image = image;
    f.exposure = last_;
    f.sequence = ++sequence_;
    return f;
  }

 private:
  std::vector<std::string> files_;
  std::string folder_;
  double fps_;
  bool loop_;
  size_t next_ = 0;
  Clock::time_point last_{};
  std::uint64_t sequence_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> openFolderSource(const std::string& folder, double fps, bool loop) {
  namespace fs = std::filesystem;
  checkInput(fps > 0 && fps <= 1000, "frame rate must lie in (0, 1000]");
  std::error_code ec;
  checkInput(fs::is_directory(folder, ec), folder + " is not a folder");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff")
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  checkInput(!files.empty(), "folder " + folder + " holds no image (png, jpg, bmp, tif)");
  return std::make_unique<FolderSource>(std::move(files), folder, fps, loop);
}

}  // namespace vigil::hw
