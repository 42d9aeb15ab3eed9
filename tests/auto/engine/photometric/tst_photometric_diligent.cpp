// Vigil's photometric stereo on real photographs (DiLiGenT ball, cat, pot1; see
// ../shared/data/README.md): the mean angular error over the whole mask must be at or below
// the README's reference for the plain solve, with two lights (44 & 92, x–z plane) and with all
// 96 (Woodham). Skipped with a message when the data folder is absent.

#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>

#include "vigil/photometric/diligent_dataset.h"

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
