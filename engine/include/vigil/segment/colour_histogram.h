#pragma once
// The colour histogram FCM clusters instead of the pixels: every pixel of an 8-bit image
// falls into a cubic bin of 2^(8-bits) levels per channel; a bin is one weighted point at the
// mean colour of its pixels, its weight the pixel count. Images with few colours (at most
// kExactColourLimit occupied bins) are described exactly instead: one point per distinct
// colour, so clustering them is clustering the pixels.

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace vigil::segment {

struct ColourHistogram {
  // One point per occupied bin (or per distinct colour when exact): mean B, G, R.
  std::vector<cv::Vec3f> colours;
  std::vector<double> weights;  // pixel counts, all > 0
  // Sum over the point's pixels of |x - mean|^2 (0 for exact colours): J_m adds
  // scatter * sum_i u^m, so the objective is the per-pixel one when u is constant in a bin.
  std::vector<double> scatter;
  double totalWeight = 0.0;     // number of pixels
  int bits = 6;                 // bits per channel of the bins
  bool exact = false;           // true: colours are the image's distinct colours
  // Bin index (b>>s)<<2k | (g>>s)<<k | (r>>s), k = bits, s = 8 - bits, of each point, to map
  // pixels back to points; exact histograms use 24-bit keys b<<16 | g<<8 | r instead.
  std::vector<std::uint32_t> keys;

  int size() const { return static_cast<int>(colours.size()); }
};

// Distinct colours above which an image is described by bins rather than exact colours.
constexpr int kExactColourLimit = 4096;

// Builds the histogram of an 8-bit BGR (CV_8UC3), BGRA (alpha ignored) or grey (CV_8UC1,
// B = G = R) image. bits in 4..7. Throws InputError on an empty image or another type.
ColourHistogram buildColourHistogram(const cv::Mat& image, int bits = 6);

// The image as CV_8UC3 BGR (grey replicated, alpha dropped); InputError on other types.
cv::Mat toBgr8(const cv::Mat& image, const char* what = "image");

}  // namespace vigil::segment
