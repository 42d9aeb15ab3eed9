#include "vigil/photometric/light_rise.h"

#include <opencv2/imgproc.hpp>

#include <string>

#include "vigil/core/error.h"

namespace vigil {

std::vector<LightRise> lightRises(const cv::Mat& ambient, const std::vector<cv::Mat>& lit, const cv::Rect& region) {
  checkInput(!ambient.empty() && ambient.type() == CV_8UC3, "the ambient frame must be an 8-bit colour image");
  const cv::Rect r = region & cv::Rect(0, 0, ambient.cols, ambient.rows);
  checkInput(r.area() > 0, "the region lies outside the picture");
  auto level = [&](const cv::Mat& image) {
    cv::Mat grey;
    cv::cvtColor(image(r), grey, cv::COLOR_BGR2GRAY);
    return cv::mean(grey)[0];
  };
  const double base = level(ambient);
  std::vector<LightRise> out;
  for (std::size_t k = 0; k < lit.size(); ++k) {
    checkInput(lit[k].size() == ambient.size() && lit[k].type() == ambient.type(),
               "light frame " + std::to_string(k + 1) + " is not of the ambient frame's size and type");
    const double l = level(lit[k]);
    out.push_back({base, l, l - base});
  }
  return out;
}

}  // namespace vigil
