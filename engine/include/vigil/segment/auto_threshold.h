#pragma once
// The 16 automatic global thresholds of ImageJ's Auto_Threshold / ij.process.AutoThresholder
// (G. Landini), ported from their published logic onto a 256-bin histogram of an 8-bit
// channel. The result t splits the levels into [0, t] and [t + 1, 255]: bright objects are
// the pixels > t, as ImageJ's "white objects on black background".
//
// ImageJ semantics kept on purpose (quirks included):
// - Every method first checks for a bilevel histogram: with exactly two occupied levels
//   a < b the result is b - 1; with one occupied level v > 0 it is v - 1 (ImageJ 1.54's
//   bilevel(), bilevelSubtractOne). Vigil's deviation: one occupied level 0 gives 0 (ImageJ
//   runs the method on that histogram, where most of them divide by zero).
// - default: ImageJ's "Default" = IJ_IsoData, the old ImageJ iterative intermeans with the
//   histogram's mode clipped to 1.5x the second-highest count when it exceeds twice it, and
//   the counts of levels 0 and 255 ignored; the result is round((mean_low + mean_high) / 2).
// - isodata: Auto_Threshold's own IsoData: G from the first occupied level + 1 upward until
//   G == round((L + H) / 2), with L the mean of levels < G and H of levels > G, both
//   truncated to integers (ImageJ's int arithmetic); G itself is in neither class.
// - huang: the original Huang-Wang fuzzy entropy (not Huang2), object means over [0, t]
//   and [t + 1, 255]; sums in double here (ImageJ's int sums overflow on huge images).
// - intermodes / minimum: the histogram is smoothed by 3-point means until it has exactly
//   two strict local maxima (at most 10000 times, else 0); intermodes gives
//   floor((j + k) / 2), minimum the first i after the start with h[i-1] > h[i] <= h[i+1]
//   (so the low end of a flat valley, not its middle).
// - li: iterative minimum cross-entropy with integer-rounded iterates, tolerance 0.5.
// - mean: floor of the mean level.  percentile: the level whose cumulative share is closest
//   to 50 %.  moments: Tsai's moment-preserving threshold, the first level whose cumulative
//   share exceeds p0.  minerror: Kittler-Illingworth iterated from `mean`, floor of the
//   quadratic's root; stops at the current value when the root is imaginary or NaN.
// - maxentropy (Kapur), renyientropy (Kapur-Sahoo-Wong with alpha 0.5, 1, 2 combined),
//   shanbhag, yen, otsu (Celebi's version: first maximum of the between-class variance),
//   triangle (Zack, with Landini's choice of the longer tail and the line to the empty
//   level next to the last occupied one, then one level back).
// Every result is clamped to [0, 255] (ImageJ maps its -1 "not found" to 0).

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vigil::segment {

enum class ThresholdMethod {
  Default, Huang, Intermodes, IsoData, Li, MaxEntropy, Mean, MinError, Minimum, Moments,
  Otsu, Percentile, RenyiEntropy, Shanbhag, Triangle, Yen
};

using Histogram256 = std::array<std::int64_t, 256>;

// The 16 methods in the order above, and their lower-case names ("default", "huang", ...).
const std::vector<ThresholdMethod>& allThresholdMethods();
const char* toString(ThresholdMethod method);
// InputError naming the known methods for an unknown name.
ThresholdMethod thresholdMethodFromString(const std::string& name);

// The threshold of a histogram. InputError for a histogram without any count.
int autoThreshold(const Histogram256& histogram, ThresholdMethod method);

// Histogram of one channel of an 8-bit image: channel -1 = grey (BGR converted with
// cv::COLOR_BGR2GRAY; grey images as they are), 0/1/2 = B/G/R of a colour image.
// InputError on an empty image, a non-8-bit image or a channel the image lacks.
Histogram256 channelHistogram(const cv::Mat& image, int channel = -1);

}  // namespace vigil::segment
