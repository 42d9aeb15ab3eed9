// Vigil's photometric stereo on real photographs (DiLiGenT ball, cat, pot1; see
// ../shared/data/README.md): the mean angular error over the whole mask must be at or below
// the README's reference for the plain solve, with two lights (44 & 92, x–z plane) and with all
// 96 (Woodham). Skipped with a message when the data folder is absent.

#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>

#include <iostream>
#include <sstream>

#include "vigil/photometric/diligent_dataset.h"
#include "vigil/photometric/luminance.h"
#include "vigil/photometric/photometric_files.h"

namespace vigil {
namespace {

std::string dataDir() {
  if (const char* env = std::getenv("VIGIL_PS_DATA")) return env;
  return VIGIL_PS_DATA_DIR;
}

struct Reference {
  const char* object;
  double twoLights;  // 44 & 92, x–z plane
  double allLights;  // Woodham, 96 lights
};

PhotometricOptions evalOptions() {
  PhotometricOptions o;
  o.darkThreshold = 0.0;  // as vigil-cli ps-eval
  o.completeShadows = true;
  return o;
}

class Diligent : public ::testing::TestWithParam<Reference> {
 protected:
  void SetUp() override {
    folder_ = dataDir() + "/" + GetParam().object;
    if (!isDiligentObject(folder_))
      GTEST_SKIP() << "DiLiGenT data not found at " << folder_
                   << " (set VIGIL_PS_DATA to the folder holding ball_crop8 etc.)";
  }
  std::string folder_;
};

TEST_P(Diligent, TwoLightsAtOrBelowThePlainSolveReference) {
  const DiligentObject o = loadDiligentObject(folder_);
  const PsEvaluation e = evaluateDiligent(o, {44, 92}, evalOptions());
  EXPECT_FALSE(e.full3d);
  EXPECT_GT(e.coveredFraction, 0.9);
  // The README rounds to 0.01 degrees.
  EXPECT_LE(e.meanErrorDeg, GetParam().twoLights + 0.005) << o.name;
  // Over the measured pixels alone the error is lower still.
  EXPECT_LE(e.meanErrorMeasuredDeg, e.meanErrorDeg + 1e-9);
}

TEST_P(Diligent, AllLightsAtOrBelowTheWoodhamReference) {
  const DiligentObject o = loadDiligentObject(folder_);
  std::vector<int> all;
  for (int k = 1; k <= static_cast<int>(o.directions.size()); ++k) all.push_back(k);
  const PsEvaluation e = evaluateDiligent(o, all, evalOptions());
  EXPECT_TRUE(e.full3d);
  EXPECT_GT(e.validFraction, 0.99);
  EXPECT_LE(e.meanErrorDeg, GetParam().allLights) << o.name;
}

// `vigil-cli normals --image 044.png --light x,y,z,e --image 092.png --light x,y,z,e` (the
// light table's direction and luminance intensity; the solve policy with attached-shadow
// completion, smoothing 1.5, and --dark 0 as ps-eval: these frames have no ambient and no noise
// floor) covers the object, and over the pixels it covers its error is no worse than the
// plain 2×2 solve's there. With the default dark threshold (0.02, for 8-bit camera frames
// with ambient and noise) pot1, a dim object, is covered less.
TEST_P(Diligent, NormalsCommandCoversTheObjectNoWorseThanThePlainSolve) {
  const DiligentObject o = loadDiligentObject(folder_);
  std::vector<std::string> images, specs;
  std::vector<LightSource> plainLights;
  std::vector<cv::Mat> plainFrames;
  for (int k : {44, 92}) {
    const Eigen::Vector3d& d = o.directions[k - 1];
    const Eigen::Vector3d& rgb = o.intensities[k - 1];
    images.push_back(o.imageFiles[k - 1]);
    std::ostringstream spec;
    spec.precision(9);
    spec << d.x() << "," << d.y() << "," << d.z() << "," << 0.299 * rgb.x() + 0.587 * rgb.y() + 0.114 * rgb.z();
    specs.push_back(spec.str());
    plainLights.push_back(LightSource::distant(d, 1.0));
    plainFrames.push_back(toLuminance(readImageFile(images.back(), "image"), 0.98, cv::Scalar(rgb.z(), rgb.y(), rgb.x())));
  }
  const PhotometricSet set = loadPhotometricSet(images, specs, "", 2.0);
  const NormalMap p = PhotometricStereo(plainLights, evalOptions()).solve(plainFrames);
  const cv::Mat ref = angularErrorDeg(p, o.normals, o.mask);
  for (double dark : {0.0, 0.02}) {
    PhotometricOptions policy = PhotometricOptions::policy();
    policy.darkThreshold = dark;
    const NormalMap m = PhotometricStereo(set.lights, policy).solveImages(set.images, set.ambient);
    const cv::Mat err = angularErrorDeg(m, o.normals, o.mask);
    double sum = 0.0, refSum = 0.0;
    int covered = 0;
    for (int y = 0; y < err.rows; ++y)
      for (int x = 0; x < err.cols; ++x) {
        if (err.at<float>(y, x) < 0.0f || ref.at<float>(y, x) < 0.0f) continue;
        sum += err.at<float>(y, x), refSum += ref.at<float>(y, x), ++covered;
      }
    const double coverage = covered / static_cast<double>(cv::countNonZero(o.mask));
    std::cout << o.name << ", dark " << dark << ": normals covers " << 100.0 * coverage
              << " % of the object, mean " << sum / covered << " deg; the plain 2x2 solve there "
              << refSum / covered << " deg" << std::endl;
    if (dark > 0.0) continue;  // reported, not a target
    EXPECT_GE(coverage, 0.9) << o.name;
    EXPECT_LE(sum / covered, refSum / covered) << o.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Objects, Diligent,
                         ::testing::Values(Reference{"ball_crop8", 5.12, 4.49},
                                           Reference{"cat_crop8", 7.32, 8.76},
                                           Reference{"pot1_crop8", 10.42, 9.83}),
                         [](const ::testing::TestParamInfo<Reference>& p) {
                           const std::string name = p.param.object;
                           return name.substr(0, name.find('_'));
                         });

}  // namespace
}  // namespace vigil
