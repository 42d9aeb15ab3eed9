#include "vigil/photometric/diligent_dataset.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "vigil/core/error.h"
#include "vigil/photometric/luminance.h"
#include "vigil/photometric/photometric_files.h"

namespace vigil {
namespace {

namespace fs = std::filesystem;

std::vector<Eigen::Vector3d> readTriples(const fs::path& file) {
  std::ifstream in(file);
  checkInput(in.good(), "cannot read " + file.string());
  std::vector<Eigen::Vector3d> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream s(line);
    Eigen::Vector3d v;
    checkInput(static_cast<bool>(s >> v.x() >> v.y() >> v.z()) && v.allFinite(),
               file.string() + " line " + std::to_string(number) + " is not three numbers");
    rows.push_back(v);
  }
  return rows;
}

}  // namespace

bool isDiligentObject(const std::string& folder) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(folder) / "light_directions.txt", ec);
}

DiligentObject loadDiligentObject(const std::string& folder) {
  const fs::path dir(folder);
  checkInput(isDiligentObject(folder),
             "\"" + folder + "\" is not a DiLiGenT object folder (no light_directions.txt)");
  DiligentObject o;
  o.folder = folder;
  o.name = dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
  o.directions = readTriples(dir / "light_directions.txt");
  o.intensities = readTriples(dir / "light_intensities.txt");
  checkInput(o.directions.size() == o.intensities.size(),
             folder + ": " + std::to_string(o.directions.size()) + " light directions but " +
                 std::to_string(o.intensities.size()) + " intensities");
  std::ifstream names(dir / "filenames.txt");
  std::string name;
  while (names >> name) o.imageFiles.push_back((dir / "images" / name).string());
  if (o.imageFiles.empty()) {
    for (size_t k = 0; k < o.directions.size(); ++k) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%03zu.png", k + 1);
      o.imageFiles.push_back((dir / "images" / buf).string());
    }
  }
  checkInput(o.imageFiles.size() == o.directions.size(),
             folder + ": " + std::to_string(o.imageFiles.size()) + " image names but " +
                 std::to_string(o.directions.size()) + " lights");
  cv::Mat mask = readImageFile((dir / "mask.png").string(), "mask");
  if (mask.channels() > 1) cv::extractChannel(mask, mask, 0);
  o.mask = mask > 0;
  cv::Mat gt = readImageFile((dir / "normals_gt_16bit.png").string(), "ground-truth normals");
  checkInput(gt.channels() == 3 && gt.size() == o.mask.size(),
             folder + ": ground-truth normals must be RGB of the mask's size");
  cv::Mat f;
  gt.convertTo(f, CV_32FC3, 2.0 / (gt.depth() == CV_16U ? 65535.0 : 255.0), -1.0);
  // BGR as read = (n_z, n_y, n_x): reorder to (x, y, z).
  cv::Mat xyz;
  cv::cvtColor(f, xyz, cv::COLOR_BGR2RGB);
  o.normals = xyz;
  return o;
}

cv::Mat angularErrorDeg(const NormalMap& est, const cv::Mat& truthXyz, const cv::Mat& mask,
                        bool uncoveredAsFrontal) {
  cv::Mat err(est.mask.size(), CV_32F, cv::Scalar(-1.0f));
  for (int y = 0; y < err.rows; ++y) {
    for (int x = 0; x < err.cols; ++x) {
      if (!mask.at<std::uint8_t>(y, x)) continue;
      const bool covered = est.mask.at<std::uint8_t>(y, x) ||
                           (!est.completed.empty() && est.completed.at<std::uint8_t>(y, x));
      if (!covered && !uncoveredAsFrontal) continue;
      const cv::Vec3f t = truthXyz.at<cv::Vec3f>(y, x);
      double e[3] = {0.0, 0.0, 1.0};
      if (covered) {
        e[0] = est.nx.at<float>(y, x);
        e[1] = est.full3d() ? est.ny.at<float>(y, x) : 0.0f;
        e[2] = est.nz.at<float>(y, x);
      }
      double g[3] = {t[0], est.full3d() ? t[1] : 0.0, t[2]};
      const double ne = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      const double ng = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      if (ne <= 0.0 || ng <= 0.0) continue;
      const double c = (e[0] * g[0] + e[1] * g[1] + e[2] * g[2]) / (ne * ng);
      err.at<float>(y, x) = static_cast<float>(std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI);
    }
  }
  return err;
}

PsEvaluation evaluateDiligent(const DiligentObject& object, const std::vector<int>& lights,
                              const PhotometricOptions& options) {
  const int count = static_cast<int>(object.directions.size());
  checkInput(lights.size() >= 2, "ps-eval needs at least 2 lights");
  std::vector<LightSource> sources;
  std::vector<cv::Mat> frames;
  for (int k : lights) {
    checkInput(k >= 1 && k <= count, "light number " + std::to_string(k) + " is outside 1.." +
                                         std::to_string(count) + " of " + object.name);
    const Eigen::Vector3d& d = object.directions[k - 1];
    sources.push_back(LightSource::distant(d, 1.0));
    const cv::Mat image = readImageFile(object.imageFiles[k - 1], "image " + std::to_string(k));
    checkInput(image.size() == object.mask.size(),
               object.imageFiles[k - 1] + " is " + sizeToString(image.cols, image.rows) +
                   " but the mask is " + sizeToString(object.mask.cols, object.mask.rows));
    const Eigen::Vector3d& rgb = object.intensities[k - 1];
    frames.push_back(toLuminance(image, options.saturationLevel, cv::Scalar(rgb.z(), rgb.y(), rgb.x())));
  }
  const PhotometricStereo ps(sources, options);
  const auto start = std::chrono::steady_clock::now();
  const NormalMap map = ps.solve(frames);
  PsEvaluation r;
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  r.name = object.name;
  r.lights = lights;
  r.full3d = ps.full3d();
  const cv::Mat err = angularErrorDeg(map, object.normals, object.mask, true);
  std::vector<float> values;
  double measuredSum = 0.0, maskSum = 0.0;
  int measured = 0, covered = 0, all = 0;
  for (int y = 0; y < err.rows; ++y) {
    for (int x = 0; x < err.cols; ++x) {
      if (err.at<float>(y, x) < 0.0f) continue;
      maskSum += err.at<float>(y, x), ++all;
      if (map.mask.at<std::uint8_t>(y, x)) measuredSum += err.at<float>(y, x), ++measured;
      if (map.mask.at<std::uint8_t>(y, x) ||
          (!map.completed.empty() && map.completed.at<std::uint8_t>(y, x))) {
        ++covered;
        values.push_back(err.at<float>(y, x));
      }
    }
  }
  r.meanErrorMaskDeg = all > 0 ? maskSum / all : 0.0;
  r.maskPixels = cv::countNonZero(object.mask);
  r.validFraction = r.maskPixels > 0 ? static_cast<double>(measured) / r.maskPixels : 0.0;
  r.coveredFraction = r.maskPixels > 0 ? static_cast<double>(covered) / r.maskPixels : 0.0;
  r.meanErrorMeasuredDeg = measured > 0 ? measuredSum / measured : 0.0;
  if (!values.empty()) {
    double sum = 0.0;
    for (float v : values) sum += v;
    r.meanErrorDeg = sum / static_cast<double>(values.size());
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    r.medianErrorDeg = values[values.size() / 2];
  }
  return r;
}

}  // namespace vigil
