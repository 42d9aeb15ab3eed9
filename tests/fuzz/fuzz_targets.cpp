// The fuzz entry points (fuzz_targets.h): file-based parsers get their bytes as a file in a
// private scratch folder, with the extension their loader dispatches on.
#include "fuzz_targets.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <opencv2/core.hpp>

#include "option_parsers.h"
#include "vigil/core/error.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/station/station_config.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/photometric/diligent_dataset.h"
#include "vigil/photometric/photometric_files.h"
#include "vigil/planes/cloud_io.h"
#include "vigil/zones/zone.h"

namespace vigil::fuzz {
namespace fs = std::filesystem;

namespace {

// The typed refusals every parser may answer bad bytes with.
template <typename F>
void refusalsAllowed(F&& body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const OutputError&) {
  } catch (const hw::DeviceError&) {
  }
}

void require(bool condition, const std::string& what) {
  if (!condition) throw PropertyViolation(what);
}

std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

void requireFinitePoints(const std::vector<Eigen::Vector3f>& points, const char* who) {
  require(!points.empty(), std::string(who) + " returned no point without refusing");
  for (const Eigen::Vector3f& p : points) require(p.allFinite(), std::string(who) + " returned a non-finite point");
}

void loadCloudFile(const std::uint8_t* data, std::size_t size, const char* name,
                   const std::optional<planes::DepthIntrinsics>& intrinsics = std::nullopt) {
  const std::string path = scratchDir() + "/" + name;
  writeFile(path, text(data, size));
  refusalsAllowed([&] { requireFinitePoints(planes::loadCloud(path, intrinsics), name); });
}

}  // namespace

const std::string& scratchDir() {
  static const std::string dir = [] {
    std::string pattern = (fs::temp_directory_path() / "vigil-fuzz-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a scratch folder");
    static std::string removeAtExit;
    removeAtExit = pattern;
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(removeAtExit, ignored);
    });
    return pattern;
  }();
  return dir;
}

void writeFile(const std::string& path, const std::string& bytes) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write the scratch file " + path);
}

std::vector<std::string> splitFiles(const std::uint8_t* data, std::size_t size) {
  const std::string all = text(data, size), separator = kFileSeparator;
  std::vector<std::string> files;
  std::size_t at = 0;
  for (std::size_t next; (next = all.find(separator, at)) != std::string::npos; at = next + separator.size())
    files.push_back(all.substr(at, next - at));
  files.push_back(all.substr(at));
  return files;
}

std::string joinFiles(const std::vector<std::string>& files) {
  std::string out;
  for (std::size_t i = 0; i < files.size(); ++i) out += (i ? kFileSeparator : "") + files[i];
  return out;
}

void stationFile(const std::uint8_t* data, std::size_t size) {
  refusalsAllowed([&] {
    const hw::StationConfig read = hw::parseStationConfig(text(data, size), "fuzzed station file");
    require(!read.cameras.empty(), "a station file without a camera was accepted");
    // The commissioning window saves what it read: saved again, it must read back the same.
    const std::string saved = hw::stationConfigJson(read);
    const hw::StationConfig back = hw::parseStationConfig(saved, "saved station file");
    require(hw::stationConfigJson(back) == saved, "a station file read, saved and read again changed");
    // What the workstation asks of it before it runs the cameras.
    (void)read.problems();
    for (const hw::CameraConfig& c : read.cameras) {
      require(read.camera(c.name) != nullptr, "a camera cannot be found by its name");
      require(c.lightCount() >= 0, "a camera has fewer than no lights");
      (void)c.source.describe();
      if (c.calibration && c.calibration->width > 0 && c.calibration->height > 0) {
        // A half-size sub-stream of the same shape.
        const hw::CameraCalibration half =
            c.calibration->scaledTo(std::max(1, c.calibration->width / 2), std::max(1, c.calibration->height / 2));
        require(std::isfinite(half.focalPx) && std::isfinite(half.cx) && std::isfinite(half.cy),
                "a scaled calibration is not finite");
      }
    }
  });
}

void zonesFile(const std::uint8_t* data, std::size_t size) {
  refusalsAllowed([&] {
    const zones::CameraZones read = zones::parseZones(text(data, size), "fuzzed zones file");
    // The commissioning window saves what it read: it must read back the same.
    const zones::CameraZones back = zones::parseZones(zones::zonesToJson(read), "saved zones");
    require(back.camera == read.camera && back.imageSize == read.imageSize && back.zones.size() == read.zones.size(),
            "a zones file read, saved and read again changed");
    for (std::size_t i = 0; i < read.zones.size(); ++i)
      require(back.zones[i].name == read.zones[i].name && back.zones[i].kind == read.zones[i].kind &&
                  back.zones[i].polygon == read.zones[i].polygon && back.zones[i].centres == read.zones[i].centres &&
                  back.zones[i].cluster == read.zones[i].cluster,
              "zone " + std::to_string(i + 1) + " changed when saved and read again");
    // The live watch's use: scaled to the stream (a small one of the same shape), then masks.
    const int longest = std::max(read.imageSize.width, read.imageSize.height);
    const cv::Size stream(std::max(1, static_cast<int>(std::lround(64.0 * read.imageSize.width / longest))),
                          std::max(1, static_cast<int>(std::lround(64.0 * read.imageSize.height / longest))));
    const zones::CameraZones scaled = read.scaledTo(stream);
    const cv::Mat background(stream, CV_8UC3, cv::Scalar(40, 200, 220));
    for (const zones::Zone& z : scaled.zones) {
      const cv::Mat mask = zones::zoneMask(z, stream, background);
      require(mask.size() == stream && mask.type() == CV_8U, "a zone mask has the wrong size or type");
    }
  });
}

void pcdCloud(const std::uint8_t* data, std::size_t size) { loadCloudFile(data, size, "cloud.pcd"); }
void plyCloud(const std::uint8_t* data, std::size_t size) { loadCloudFile(data, size, "cloud.ply"); }

void depthPng(const std::uint8_t* data, std::size_t size) {
  const std::string all = text(data, size);
  const std::size_t line = all.find('\n');
  if (line == std::string::npos) return;
  std::optional<planes::DepthIntrinsics> k;
  try {
    k = cli::parseIntrinsics(all.substr(0, line));
  } catch (const InputError&) {
    return;  // vigil-cli stops here (cliOptions fuzzes the option itself)
  }
  const std::string png = all.substr(line + 1);
  loadCloudFile(reinterpret_cast<const std::uint8_t*>(png.data()), png.size(), "depth.png", k);
}

void evidenceFile(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchDir() + "/evidence.sqlite";
  for (const char* side : {"-wal", "-shm", "-journal"}) {
    std::error_code ignored;
    fs::remove(path + side, ignored);
  }
  writeFile(path, text(data, size));
  refusalsAllowed([&] {
    const incidents::VerifyReport report = incidents::verifyFile(path);
    require(report.kind == "evidence file" || report.kind == "incident database", "verify named no kind");
    require(report.incidents >= 0 && report.blobs >= 0 && report.auditRows >= 0, "verify counted below zero");
  });
}

// The DiLiGenT object's files, in the order of the input's parts.
static const char* const kDiligentFiles[] = {"light_directions.txt", "light_intensities.txt", "filenames.txt",
                                             "mask.png", "normals_gt_16bit.png", "images/001.png",
                                             "images/002.png"};

void diligentFolder(const std::uint8_t* data, std::size_t size) {
  const std::string folder = scratchDir() + "/diligent";
  std::error_code ignored;
  fs::remove_all(folder, ignored);
  fs::create_directories(folder + "/images");
  const std::vector<std::string> parts = splitFiles(data, size);
  for (std::size_t i = 0; i < parts.size() && i < std::size(kDiligentFiles); ++i)
    writeFile(folder + "/" + kDiligentFiles[i], parts[i]);
  refusalsAllowed([&] {
    const DiligentObject o = loadDiligentObject(folder);
    require(o.directions.size() == o.intensities.size() && o.imageFiles.size() == o.directions.size(),
            "a DiLiGenT object's tables differ in length");
    require(o.mask.type() == CV_8U && o.normals.type() == CV_32FC3 && o.mask.size() == o.normals.size(),
            "a DiLiGenT object's mask and normals differ");
    require(cv::checkRange(o.normals), "a DiLiGenT object's ground truth is not finite");
    // ps-eval goes on with lights 1 and 2 (their images are the input's last parts).
    const PsEvaluation e = evaluateDiligent(o, {1, 2}, PhotometricOptions{});
    require(std::isfinite(e.meanErrorDeg) && std::isfinite(e.meanErrorMaskDeg), "ps-eval gave a non-finite error");
  });
}

void photometricSet(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = splitFiles(data, size);
  if (parts.size() < 3) return;
  std::vector<std::string> specs, images;
  std::stringstream lines(parts[0]);
  for (std::string spec; std::getline(lines, spec);) specs.push_back(spec);
  const std::string folder = scratchDir() + "/photometric";
  for (std::size_t i = 1; i + 1 < parts.size() && i <= 8; ++i) {
    images.push_back(folder + "/light" + std::to_string(i) + ".png");
    writeFile(images.back(), parts[i]);
  }
  const std::string ambient = folder + "/ambient.png";
  writeFile(ambient, parts.back());
  refusalsAllowed([&] {
    const PhotometricSet set = loadPhotometricSet(images, specs, ambient, 2.0);
    require(set.images.size() == set.lights.size() && set.images.size() >= 2, "a photometric set lost an image");
    for (const LightSource& l : set.lights)
      require(l.direction.allFinite() && std::abs(l.direction.norm() - 1.0) < 1e-9, "a light's direction is not unit");
    for (const cv::Mat& im : set.images) require(im.size() == set.images[0].size(), "a set's images differ in size");
  });
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"station_file", stationFile},     {"zones_file", zonesFile},     {"pcd_cloud", pcdCloud},       {"ply_cloud", plyCloud},
      {"depth_png", depthPng},           {"evidence_file", evidenceFile}, {"relay_replies", relayReplies},
      {"cli_options", cliOptions},       {"diligent_folder", diligentFolder},
      {"photometric_set", photometricSet}, {"display_text", displayedText}};
  return all;
}

}  // namespace vigil::fuzz
