// The depth sources: the simulated station's Kinect-class camera and folder playback.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "vigil/core/error.h"
#include "vigil/hw/depth_source.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/sim/renderer.h"
#include "vigil/hw/sim/sim_station.h"
#ifdef VIGIL_HAVE_PLANES
#include "vigil/planes/cloud_io.h"
#endif

namespace vigil::hw {
namespace {

Clock::duration periodOf(double fps) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / fps));
}

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// The station's depth camera: slot k exposed at start + k / fps, the walking people where
// they are then; the static station cast once.
class SimDepthSource : public DepthSource {
 public:
  SimDepthSource(std::shared_ptr<SimStation> station, const sim::KinectModel& model,
                 const std::optional<Eigen::Isometry3d>& pose, double fps)
      : station_(std::move(station)), model_(model), fps_(fps),
        camera_(sim::depthCameraOf(station_->world().camera, model)) {
    const sim::LightRig none;
    static_ = sim::renderGeometry(station_->world().scene, camera_, none);
    pose_ = pose.value_or(Eigen::Isometry3d(Eigen::Translation3d(model.baseline)));
    const Intrinsics k = model.intrinsics();
    intrinsics_ = {k.fx, k.fy, k.cx, k.cy, k.width, k.height};
  }
  std::string name() const override { return station_->options().cameraName + " (depth)"; }
  double nominalFps() const override { return fps_; }
  std::optional<DepthFrame> grab(std::chrono::milliseconds timeout) override {
    const double elapsed = std::chrono::duration<double>(Clock::now() - station_->start()).count();
    const auto current = static_cast<std::uint64_t>(std::max(0.0, std::floor(elapsed * fps_)));
    const std::uint64_t slot = std::max(last_ + 1, current);
    const auto exposure = station_->start() + std::chrono::duration_cast<Clock::duration>(
                                                  std::chrono::duration<double>(slot / fps_));
    if (exposure > Clock::now() + timeout) {
      std::this_thread::sleep_for(timeout);
      return std::nullopt;
    }
    const double t = std::chrono::duration<double>(exposure - station_->start()).count();
    const sim::Scene walkers = sim::buildWalkers(station_->options().scene, t, nullptr);
    const sim::LightRig none;
    const cv::Mat range = walkers.size() == 0
                              ? static_.depth
                              : sim::renderWithDynamic(station_->world().scene, static_, walkers, camera_, none).depth;
    DepthFrame f;
    f.depthMm = sim::kinectReading(sim::depthAlongAxis(range, camera_), model_, station_->options().scene.seed * 1000003ull + slot);
    f.intrinsics = intrinsics_;
    f.colourFromDepth = pose_;
    std::this_thread::sleep_until(exposure);
    f.exposure = exposure;
    f.sequence = ++sequence_;
    last_ = slot;
    return f;
  }

 private:
  std::shared_ptr<SimStation> station_;
  sim::KinectModel model_;
  double fps_;
  PinholeCamera camera_;
  sim::GeometryBuffers static_;
  Eigen::Isometry3d pose_;
  DepthIntrinsicsPx intrinsics_;
  std::uint64_t last_ = 0, sequence_ = 0;
};

// Depth PNGs (16-bit mm), PCD and PLY files of a folder in name order.
class FolderDepthSource : public DepthSource {
 public:
  FolderDepthSource(std::vector<std::filesystem::path> files, const DepthSourceSpec& spec)
      : files_(std::move(files)), spec_(spec) {}
  std::string name() const override { return spec_.path; }
  double nominalFps() const override { return spec_.fps; }
  std::optional<DepthFrame> grab(std::chrono::milliseconds timeout) override {
    if (next_ >= files_.size()) {
      if (!spec_.loop) throw DeviceError("depth folder " + spec_.path + " has no more frames");
      next_ = 0;
    }
    const auto due = last_ + periodOf(spec_.fps);
    if (due > Clock::now() + timeout) {
      std::this_thread::sleep_for(timeout);
      return std::nullopt;
    }
    std::this_thread::sleep_until(due);
    const std::filesystem::path& file = files_[next_++];
    std::error_code ec;
    if (!std::filesystem::is_directory(spec_.path, ec) || !std::filesystem::is_regular_file(file, ec))
      throw DeviceUnplugged("depth folder " + spec_.path + ": " + file.filename().string() +
                            " went away during playback (disk or share unmounted?)");
    DepthFrame f;
    const std::string who = "depth frame " + file.string();
    if (lowerExtension(file) == ".png") {
      f.depthMm = cv::imread(file.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
      checkInput(!f.depthMm.empty(), "cannot read the " + who);
      f.intrinsics = *spec_.intrinsics;
    } else {
#ifdef VIGIL_HAVE_PLANES
      f.cloud = planes::loadCloud(file.string());
#else
      throw InputError(who + ": this build reads no PCD/PLY (built without PCL)");
#endif
    }
    f.colourFromDepth = spec_.colourFromDepth.value_or(Eigen::Isometry3d::Identity());
    checkDepthFrame(f, who);
    last_ = Clock::now();
    f.exposure = last_;
    f.sequence = ++sequence_;
    return f;
  }

 private:
  std::vector<std::filesystem::path> files_;
  DepthSourceSpec spec_;
  std::size_t next_ = 0;
  Clock::time_point last_{};
  std::uint64_t sequence_ = 0;
};

}  // namespace

std::unique_ptr<DepthSource> openDepthSource(const DepthSourceSpec& spec) {
  checkInput(std::isfinite(spec.fps) && spec.fps > 0 && spec.fps <= 120,
             "depth: fps must lie in (0, 120], got " + std::to_string(spec.fps));
  checkInput(!spec.colourFromDepth || spec.colourFromDepth->matrix().allFinite(),
             "depth: the pose relative to the colour camera is not finite");
  if (spec.kind == "sim") {
    checkInput(spec.station != nullptr, "depth: the simulated depth camera needs its station");
    spec.model.check();
    return std::make_unique<SimDepthSource>(spec.station, spec.model, spec.colourFromDepth, spec.fps);
  }
  checkInput(spec.kind == "folder", "depth: unknown kind \"" + spec.kind + "\" (known: sim, folder)");
  namespace fs = std::filesystem;
  std::error_code ec;
  checkInput(!spec.path.empty() && fs::is_directory(spec.path, ec), "depth: " + spec.path + " is not a folder");
  std::vector<fs::path> files;
  bool pngs = false;
  for (const auto& e : fs::directory_iterator(spec.path, ec)) {
    const std::string ext = lowerExtension(e.path());
    if (ext == ".png" || ext == ".pcd" || ext == ".ply") files.push_back(e.path()), pngs = pngs || ext == ".png";
  }
  std::sort(files.begin(), files.end());
  checkInput(!files.empty(), "depth: folder " + spec.path + " holds no depth frame (16-bit .png, .pcd, .ply)");
  if (pngs) {
    checkInput(spec.intrinsics.has_value(), "depth: folder " + spec.path + " holds depth PNGs but no intrinsics were given");
    checkDepthIntrinsics(*spec.intrinsics, "depth folder " + spec.path);
  }
  return std::make_unique<FolderDepthSource>(std::move(files), spec);
}

}  // namespace vigil::hw
