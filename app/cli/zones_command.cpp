// vigil-cli zones: danger zones of a camera (engine/zones).
//   zones init --source sim [--seed S] [--width W --height H] --out zones.json
//       the simulated station's zones: the yellow band as a painted polygon (its outline
//       projected by the simulator's camera) and the band's FCM colour cluster of the first
//       frame, restricted to a polygon 0.4 m wider than the band.
//   zones check --zones zones.json (--video FILE | --source sim) [--seconds S]
//       runs the occupancy monitor over the stream and prints each alarm event as one JSON
//       line as it happens; with --json one summary object with every event instead.
//       The simulated station is rendered frame by frame at t = k / fps as fast as it can
//       (not in real time). --snapshots DIR writes each entry's frame, on success only.

#include <chrono>
#include <filesystem>
#include <iostream>
#include <opencv2/videoio.hpp>

#include "command.h"
#include "vigil/core/error.h"
#include "vigil/core/output_folder.h"
#include "vigil/hw/sim/sim_station.h"
#include "vigil/segment/fuzzy_cmeans.h"
#include "vigil/zones/occupancy.h"

namespace vigil::cli {
namespace {

// A stream of frames with their times: a video file or the simulated station.
class Stream {
 public:
  virtual ~Stream() = default;
  virtual std::string name() const = 0;
  virtual double fps() const = 0;
  virtual bool next(cv::Mat& frame) = 0;  // false at the end
};

class SimStream : public Stream {
 public:
  SimStream(std::uint32_t seed, int width, int height, double fps) {
    hw::SimStationOptions o;
    o.scene.seed = seed;
    o.scene.width = width;
    o.scene.height = height;
    o.fps = fps;
    station_ = std::make_unique<hw::SimStation>(o);
  }
  std::string name() const override { return "simulated station"; }
  double fps() const override { return station_->options().fps; }
  bool next(cv::Mat& frame) override {
    const auto t = station_->start() + std::chrono::duration_cast<hw::Clock::duration>(
                                           std::chrono::duration<double>(static_cast<double>(k_) / fps()));
    frame = station_->render(t, static_cast<std::uint64_t>(k_) + 16);
    ++k_;
    return true;
  }
  const hw::SimStation& station() const { return *station_; }

 private:
  std::unique_ptr<hw::SimStation> station_;
  long k_ = 0;
};

class VideoStream : public Stream {
 public:
  explicit VideoStream(const std::string& path) : path_(path) {
    checkInput(std::filesystem::is_regular_file(path), "cannot read video \"" + path + "\": no such file");
    // FFmpeg only: GStreamer's backend, when installed, floods stderr on a file it cannot decode.
    try {
      capture_.open(path, cv::CAP_FFMPEG);
    } catch (const cv::Exception&) {
    }
    checkInput(capture_.isOpened(), "cannot read video \"" + path + "\": not a video OpenCV can decode");
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0.0 && fps_ <= 1000.0)) fps_ = 15.0;
  }
  std::string name() const override { return path_; }
  double fps() const override { return fps_; }
  bool next(cv::Mat& frame) override { return capture_.read(frame) && !frame.empty(); }

 private:
  std::string path_;
  cv::VideoCapture capture_;
  double fps_ = 15.0;
};

std::vector<cv::Point2d> bandPolygon(const hw::SimStation& station, double margin, cv::Size size) {
  std::vector<cv::Point2d> quad;
  for (const Eigen::Vector2d& p : sim::bandInImage(station.world(), margin)) quad.emplace_back(p.x(), p.y());
  return zones::clipToImage(quad, size);
}

nlohmann::json eventJson(const zones::ZoneEvent& e, const std::string& snapshot) {
  auto r = [](double v) { return std::round(v * 100.0) / 100.0; };
  return {{"event", zones::toString(e.kind)}, {"zone", e.zone}, {"camera", e.camera}, {"track", e.track},
          {"frame", e.frame}, {"time", r(e.time)}, {"foot", {r(e.foot.x), r(e.foot.y)}},
          {"box", {e.box.x, e.box.y, e.box.width, e.box.height}},
          {"snapshot", snapshot.empty() ? nlohmann::json(nullptr) : nlohmann::json(snapshot)}};
}

class ZonesCommand : public Command {
 public:
  const char* name() const override { return "zones"; }
  const char* description() const override {
    return "Danger zones: init (simulated station's band) and check (alarm events of a stream)";
  }

  void define(CLI::App& app) override {
    app.require_subcommand(1);
    init_ = app.add_subcommand("init", "Write the simulated station's zones file (band polygon and colour)");
    init_->add_option("--source", source_, "Only \"sim\" (the simulated station)")->required();
    init_->add_option("--out", out_, "Zones file to write")->required();
    addSimOptions(*init_);
    init_->add_option("--clusters", clusters_, "FCM clusters of the first frame (default 6)");
    init_->add_flag("--json", json_, "Print a JSON summary");

    check_ = app.add_subcommand("check", "Alarm events of a stream against a zones file (JSON lines)");
    check_->add_option("--zones", zonesPath_, "Zones file (vigil-zones JSON)")->required();
    check_->add_option("--video", video_, "Video file");
    check_->add_option("--source", source_, "\"sim\": the simulated station");
    check_->add_option("--seconds", seconds_, "Stop after this many seconds of stream (default: sim 120, video: all)");
    check_->add_option("--snapshots", snapshots_, "Folder for each entry's frame (PNG), written on success");
    check_->add_option("--warmup", warmup_, "Frames learnt before any alarm (default 30)");
    addSimOptions(*check_);
    check_->add_flag("--json", json_, "Print one JSON summary (with every event) instead of JSON lines");
  }

  int run() override { return init_->parsed() ? runInit() : runCheck(); }

 private:
  void addSimOptions(CLI::App& app) {
    app.add_option("--seed", seed_, "sim: scene seed (default 1)");
    app.add_option("--width", width_, "sim: frame width (default 320)");
    app.add_option("--height", height_, "sim: frame height (default 240)");
    app.add_option("--fps", fps_, "sim: frame rate (default 15)");
  }

  std::unique_ptr<SimStream> openSim() {
    checkInput(source_ == "sim", "unknown source \"" + source_ + "\" (known: sim; use --video FILE for a file)");
    checkInput(std::isfinite(fps_) && fps_ > 0.0 && fps_ <= 120.0, "--fps must lie in (0, 120]");
    return std::make_unique<SimStream>(seed_, width_, height_, fps_);
  }

  int runInit() {
    checkInput(clusters_ >= 2 && clusters_ <= 12, "--clusters must lie in 2..12 for the band's colour");
    checkInput(!std::filesystem::is_directory(out_), "--out \"" + out_ + "\" is a folder; give a file name");
    auto sim = openSim();
    cv::Mat first;
    sim->next(first);
    zones::CameraZones z;
    z.camera = sim->name();
    z.imageSize = first.size();
    zones::Zone painted;
    painted.name = "yellow band";
    painted.polygon = bandPolygon(sim->station(), 0.0, first.size());
    checkInput(painted.polygon.size() >= 3, "the band is not in view of the simulated camera");
    // The colour cluster a technician would pick: the one covering most of the band.
    segment::FcmOptions o;
    o.clusters = clusters_;
    o.seed = seed_;
    const segment::FcmResult r = segment::fuzzyCMeans(first, o);
    const cv::Mat inBand = zones::zoneMask(painted, first.size());
    std::vector<int> votes(r.centres.size(), 0);
    for (int y = 0; y < first.rows; ++y)
      for (int x = 0; x < first.cols; ++x)
        if (inBand.at<std::uint8_t>(y, x)) ++votes[r.labels.at<std::uint8_t>(y, x)];
    zones::Zone colour;
    colour.name = "band colour";
    colour.kind = zones::ZoneKind::ColourCluster;
    colour.centres = r.centres;
    colour.cluster = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    colour.polygon = bandPolygon(sim->station(), 0.4, first.size());
    z.zones = {painted, colour};
    zones::saveZones(z, out_);
    if (json_) {
      printJson({{"zones", 2}, {"camera", z.camera}, {"image_size", {first.cols, first.rows}},
                 {"cluster", colour.cluster}, {"out", out_}});
    } else {
      std::cout << "wrote " << out_ << " (yellow band polygon, band colour = cluster " << colour.cluster << ")\n";
    }
    return 0;
  }

  int runCheck() {
    const long long start = nowNanoseconds();
    checkInput(video_.empty() != source_.empty(), "give exactly one of --video FILE and --source sim");
    checkInput(seconds_ == kUnset || (std::isfinite(seconds_) && seconds_ >= 0.0 && seconds_ <= 24 * 3600.0),
               "--seconds must lie in 0..86400");
    checkInput(snapshots_.empty() || !std::filesystem::is_regular_file(snapshots_),
               "--snapshots \"" + snapshots_ + "\" is a file; give a folder");
    const zones::CameraZones z = zones::loadZones(zonesPath_);
    std::unique_ptr<Stream> stream;
    if (!video_.empty()) stream = std::make_unique<VideoStream>(video_);
    else stream = openSim();
    double seconds = seconds_;
    if (seconds == kUnset) seconds = video_.empty() ? 120.0 : 1e12;
    zones::OccupancyOptions options;
    options.warmupFrames = warmup_;
    options.snapshots = !snapshots_.empty();
    zones::OccupancyMonitor monitor(z, options);
    std::unique_ptr<OutputFolder> folder;
    if (!snapshots_.empty()) folder = std::make_unique<OutputFolder>(snapshots_);

    nlohmann::json events = nlohmann::json::array();
    int enters = 0;
    auto report = [&](const zones::ZoneEvent& e) {
      std::string snap;
      if (folder && e.kind == zones::ZoneEvent::Kind::Enter && !e.snapshot.empty()) {
        snap = "enter_" + std::to_string(e.frame) + "_track" + std::to_string(e.track) + "_zone" +
               std::to_string(e.zoneIndex) + ".png";
        folder->writeImage(snap, e.snapshot);
      }
      enters += e.kind == zones::ZoneEvent::Kind::Enter;
      const nlohmann::json j = eventJson(e, snap);
      if (json_) events.push_back(j);
      else std::cout << j.dump() << std::endl;
    };
    const double fps = stream->fps();
    long k = 0;
    cv::Mat frame;
    for (; static_cast<double>(k) / fps <= seconds + 1e-9 && stream->next(frame); ++k)
      for (const zones::ZoneEvent& e : monitor.process(frame, static_cast<double>(k) / fps)) report(e);
    checkInput(k > 0, "the stream gave no frame");
    for (const zones::ZoneEvent& e : monitor.close(static_cast<double>(k - 1) / fps)) report(e);
    if (folder) folder->commit();
    if (json_) {
      printJson({{"camera", z.camera}, {"source", stream->name()}, {"frames", k}, {"fps", fps},
                 {"zones", z.zones.size()}, {"enters", enters}, {"events", events},
                 {"ms", millisecondsSince(start)}});
    }
    return 0;
  }

  CLI::App* init_ = nullptr;
  CLI::App* check_ = nullptr;
  std::string source_, out_, zonesPath_, video_, snapshots_;
  std::uint32_t seed_ = 1;
  int width_ = 320, height_ = 240, clusters_ = 6, warmup_ = 30;
  static constexpr double kUnset = -1.0;
  double fps_ = 15.0, seconds_ = kUnset;
  bool json_ = false;
};

std::unique_ptr<Command> makeZonesCommand() { return std::make_unique<ZonesCommand>(); }
const CommandRegistration kRegistered(makeZonesCommand);

}  // namespace
}  // namespace vigil::cli
