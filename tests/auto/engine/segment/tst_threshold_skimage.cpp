// ImageJ thresholds against scikit-image on real images (skimage.data: camera, coins, moon,
// page, text, brick, grass, gravel and the R, G, B planes of astronaut, chelsea, coffee,
// rocket) and synthetic ones. Needs a Python with scikit-image (skimage_thresholds.py);
// skipped without one.
//
// How the two libraries are expected to relate (and what this test asserts):
//   otsu, yen  same criterion on the same integer bins          -> exactly equal
//   mean       scikit-image returns the float mean; ImageJ floor(mean); image > t is the
//              same partition for integer images                 -> ImageJ == floor(skimage)
//   li         same fixed-point iteration, but scikit-image iterates the float threshold
//              and stops once a step is < 0.5 (it converges slowly, so that can be several
//              levels short of the fixed point), and it shifts the image to minimum 0 first;
//              ImageJ iterates integer-rounded thresholds to an exact fixed point
//              -> scikit-image's fixed point t = f(floor t) lies below ImageJ's first fixed
//              point T = round(f(T)) where f(T) - T stays near -0.5 for a while (moon: 71
//              vs 75): reported, asserted within 4 levels on images whose minimum is 0
//              (also against li_converged, scikit-image at tolerance 1e-6)
//   isodata    different fixed-point definitions (ImageJ: levels < G and > G, integer means;
//              scikit-image: <= t and > t, float means)           -> within 2 levels
//   triangle   scikit-image starts the line at the first occupied bin, ImageJ at the empty
//              level before it, and ImageJ steps one level back   -> within 1 level
//   minimum    scikit-image smooths with reflected edges over the image's range and takes
//              the argmin between the peaks; ImageJ smooths with zeros outside over 0..255
//              and takes the first valley point; on multimodal real histograms the two
//              surviving peaks can differ entirely, and ImageJ's first valley point can be
//              a dip in the left tail before the first peak         -> reported only
// Li and Minimum are asserted exactly against an independent numpy transcription of
// ImageJ's algorithms in skimage_thresholds.py (imagej_li, imagej_minimum).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>

#include "temp_dir.h"
#include "vigil/segment/auto_threshold.h"

namespace vigil::segment {
namespace {

std::string run(const std::string& command, int* status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    *status = -1;
    return out;
  }
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  *status = pclose(pipe);
  return out;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

void writeSynthetic(const test::TempDir& dir, std::vector<std::string>& paths) {
  std::mt19937 rng(21);
  const struct { double a, sa, b, sb, share; } classes[] = {
      {60, 10, 180, 15, 0.5}, {40, 6, 120, 20, 0.8}, {90, 15, 170, 15, 0.4},
      {30, 8, 220, 8, 0.9},   {120, 25, 200, 12, 0.6}, {50, 12, 150, 12, 0.5}};
  int k = 0;
  for (const auto& c : classes) {
    cv::Mat img(200, 300, CV_8U);
    std::normal_distribution<double> na(c.a, c.sa), nb(c.b, c.sb);
    std::uniform_real_distribution<double> u(0, 1);
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        img.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(u(rng) < c.share ? na(rng) : nb(rng));
    const std::string path = dir.file("synthetic" + std::to_string(k++) + ".png");
    cv::imwrite(path, img);
    paths.push_back(path);
  }
}

TEST(ThresholdSkimage, AgreesWhereTheDefinitionsAgree) {
  const std::string python = VIGIL_SKIMAGE_PYTHON;
  if (python.empty()) GTEST_SKIP() << "no Python with scikit-image (install python3-skimage)";
  test::TempDir dir;
  int status = 0;
  const std::string listed =
      run(quoted(python) + " " + quoted(VIGIL_SKIMAGE_SCRIPT) + " --export " + quoted(dir.file("real")), &status);
  if (status != 0) GTEST_SKIP() << "skimage_thresholds.py --export failed";
  std::vector<std::string> paths = nlohmann::json::parse(listed).get<std::vector<std::string>>();
  const std::size_t realCount = paths.size();
  writeSynthetic(dir, paths);
  std::string command = quoted(python) + " " + quoted(VIGIL_SKIMAGE_SCRIPT);
  for (const std::string& p : paths) command += " " + quoted(p);
  const nlohmann::json ref = nlohmann::json::parse(run(command, &status));
  ASSERT_EQ(status, 0);

  struct Tally { int exact = 0, within1 = 0, compared = 0, worst = 0; };
  std::map<std::string, Tally> tally;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::string& path = paths[k];
    (void)realCount;
    const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(img.empty()) << path;
    double minLevel;
    cv::minMaxLoc(img, &minLevel);
    const Histogram256 h = channelHistogram(img);
    const nlohmann::json& r = ref.at(path);
    std::string line = path.substr(path.find_last_of('/') + 1);
    line.resize(26, ' ');
    for (const char* name : {"otsu", "yen", "mean", "li", "li_converged", "isodata", "triangle", "minimum",
                             "imagej_li", "imagej_minimum"}) {
      const std::string n = name;
      const int ours = autoThreshold(h, thresholdMethodFromString(n == "li_converged" || n == "imagej_li" ? "li" : n == "imagej_minimum" ? "minimum" : n));
      if (r.at(name).is_null()) {
        line += std::string(" ") + name + " " + std::to_string(ours) + "/-";
        continue;
      }
      const double sk = r.at(name).get<double>();
      const int skLevel = static_cast<int>(std::floor(sk));  // image > sk  <=>  image > floor(sk)
      const int diff = std::abs(ours - skLevel);
      Tally& t = tally[name];
      ++t.compared;
      t.exact += diff == 0;
      t.within1 += diff <= 1;
      t.worst = std::max(t.worst, diff);
      char buf[64];
      std::snprintf(buf, sizeof buf, " %s %d/%d", name, ours, skLevel);
      line += buf;
      if (n == "otsu" || n == "yen" || n == "mean") {
        EXPECT_EQ(ours, skLevel) << name << " " << path;
      } else if (n == "triangle") {
        EXPECT_LE(diff, 1) << name << " " << path;
      } else if (n == "isodata") {
        EXPECT_LE(diff, 2) << name << " " << path;
      } else if ((n == "li" || n == "li_converged") && minLevel == 0) {
        EXPECT_LE(diff, 4) << name << " " << path;
      } else if (n == "imagej_li" || n == "imagej_minimum") {
        EXPECT_EQ(ours, skLevel) << name << " " << path;
      }
    }
    std::printf("  %s\n", line.c_str());
  }
  for (const auto& [name, t] : tally)
    std::printf("  %-9s exact %2d/%d, within 1 level %2d/%d, worst %d levels\n", name.c_str(),
                t.exact, t.compared, t.within1, t.compared, t.worst);
}

}  // namespace
}  // namespace vigil::segment
