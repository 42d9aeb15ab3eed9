#pragma once
// The option values of vigil-cli that are more than one number (--roi, --intrinsics, --vp and
// --floor-point, ps-eval's --lights), parsed in one place so the fuzz target
// (tests/fuzz) runs exactly what the commands run. Every bad value is an InputError with the
// option's one-line message; nothing returned is NaN or infinite.
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "number_list.h"
#include "vigil/core/error.h"
#include "vigil/core/vanishing_point.h"
#include "vigil/planes/cloud_io.h"

namespace vigil::cli {

// "x,y,w,h" in pixels, each within ±2^29 (far beyond any frame), so cv::Rect arithmetic
// on it (corners, intersections, margins) cannot overflow an int. Whether it lies inside
// the frame and is big enough is the classifier's check (its messages name the frame).
inline cv::Rect parseRoi(const std::string& text) {
  const std::string problem = "--roi \"" + text + "\" is not x,y,w,h (four integers, pixels)";
  const std::vector<int> v = parseNumberList<int>(text, problem);
  checkInput(v.size() == 4, problem);
  for (const int value : v)
    checkInput(value >= -(1 << 29) && value <= (1 << 29), "--roi \"" + text + "\" is not inside any image");
  return {v[0], v[1], v[2], v[3]};
}

// "fx,fy,cx,cy" (pixels); their meaning (positive focal lengths) is checked by the loader.
inline planes::DepthIntrinsics parseIntrinsics(const std::string& text) {
  const std::string problem = "--intrinsics \"" + text + "\" is not fx,fy,cx,cy";
  const std::vector<double> v = parseNumberList<double>(text, problem);
  checkInput(v.size() == 4, problem);
  return {v[0], v[1], v[2], v[3]};
}

// "x,y" or "x,y,w" (w = 0: at infinity, x,y its direction, not zero).
inline VanishingPoint parseVp(const std::string& text) {
  const std::string problem = "--vp \"" + text + "\" is not x,y or x,y,w";
  const std::vector<double> v = parseNumberList<double>(text, problem);
  checkInput((v.size() == 2 || v.size() == 3) && std::isfinite(v[0]) && std::isfinite(v[1]), problem);
  const double w = v.size() == 3 ? v[2] : 1.0;
  checkInput(std::isfinite(w), "--vp \"" + text + "\": w is not a number");
  if (w == 0.0) {
    checkInput(v[0] != 0.0 || v[1] != 0.0, "--vp \"" + text + "\": a point at infinity needs a direction");
    return VanishingPoint{v[0], v[1], 0.0, VpLabel::Other, 0.0};
  }
  const VanishingPoint vp{v[0] / w, v[1] / w, 1.0, VpLabel::Other, 0.0};
  checkInput(std::isfinite(vp.x) && std::isfinite(vp.y),
             "--vp \"" + text + "\" lies too far away: give it at infinity (w = 0)");
  return vp;
}

// ps-eval's "44,92" (1-based light numbers) or "all" (1..count). Range checked by the solver.
inline std::vector<int> parseLightNumbers(const std::string& text, int count) {
  std::vector<int> out;
  if (text == "all") {
    for (int k = 1; k <= count; ++k) out.push_back(k);
    return out;
  }
  return parseNumberList<int>(text, "--lights \"" + text + "\" is not a list of light numbers like 44,92 or all");
}

}  // namespace vigil::cli
